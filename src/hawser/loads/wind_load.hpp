#pragma once
// Wind force on the vessel (theory.md 2.3.3, manual 2.3.3; docs/theory/loads.md "Wind"):
//   mean   F_i = C_i(beta_w) V^2                                   (2.26)
//   gust   S_ij(omega) = 4 C_i(beta_w) C_j(beta_w) V^2 S_u(omega)  (T.1)
// beta_w = wind direction relative to the vessel (going-to), V = mean speed at the height the
// coefficients refer to, S_u the gust spectrum in angular frequency. The manual prints
// 2 C_i C_j V S (2.27), which is not a force spectrum; (T.1) is the one-sided spectrum of the
// linearised gust force 2 C V u.

#include <span>
#include <vector>

#include "hawser/core/vec.hpp"
#include "hawser/env/wind.hpp"
#include "hawser/vessel/interpolation.hpp"

namespace hawser::loads {

/// Factor of (T.1): the one-sided spectrum of 2 C V u is (2 C V)^2 S_u [-].
inline constexpr double gust_force_factor = 4.0;

struct WindLoadOptions {
    /// Height of the mean speed V the wind coefficients refer to (theory.md 2.3.3: U10 unless
    /// the coefficient data say otherwise) [m].
    double coefficient_height = env::wind_defaults::reference_height;
};

/// Mean wind force in vessel axes and what it was computed from.
struct WindForce {
    Vec6 force = Vec6::Zero();        ///< C V^2 [N, N m]
    Mat6 d_pose = Mat6::Zero();       ///< d force / d pose; only the heading column is non-zero
    Vec6 coefficients = Vec6::Zero(); ///< C(beta_w) [N s^2/m^2, N s^2/m]
    double speed = 0.0;               ///< V at the coefficient height [m/s]
    double relative_direction = 0.0;  ///< beta_w, going-to, in (-pi, pi] [rad]
};

/// The mean wind force (2.26) at pose `pose` (only the heading x6 matters). Throws InputError
/// at the member ("Wind::speed", ...) for an invalid wind.
[[nodiscard]] WindForce wind_force(const vessel::DirectionalInterpolator& coefficients,
                                   const env::Wind& wind,
                                   const Vec6& pose,
                                   const WindLoadOptions& options = {});

/// S_ij(omega) = 4 C_i C_j V^2 S_u(omega) (T.1), symmetric [N^2 s/rad, N^2 m s/rad, ...].
[[nodiscard]] Mat6
wind_gust_density(const Vec6& coefficients, double speed, const env::Wind& wind, double omega);

/// Gust force spectra on a frequency list.
struct WindGustSpectra {
    std::vector<double> omega; ///< [rad/s]
    std::vector<Mat6> density; ///< S_ij(omega[l]) of (T.1)
};
[[nodiscard]] WindGustSpectra
wind_gust_spectra(const WindForce& mean, const env::Wind& wind, std::span<const double> omega);

/// Variance of the gust force, int S_ij d omega = 4 C_i C_j V^2 sigma_u^2 [N^2, ...]: the
/// closed form of (T.1) integrated, from env::gust_variance.
[[nodiscard]] Mat6 wind_gust_covariance(const WindForce& mean, const env::Wind& wind);

} // namespace hawser::loads
