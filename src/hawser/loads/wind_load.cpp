#include "hawser/loads/wind_load.hpp"

#include "hawser/loads/frames.hpp"

namespace hawser::loads {

WindForce wind_force(const vessel::DirectionalInterpolator& coefficients,
                     const env::Wind& wind,
                     const Vec6& pose,
                     const WindLoadOptions& options) {
    env::validate(wind);
    WindForce result;
    result.speed = env::mean_speed(wind, options.coefficient_height);
    result.relative_direction = relative_direction(wind.direction, pose(component::yaw));
    const DirectionalSample c = sample(coefficients, result.relative_direction);
    const double V2 = result.speed * result.speed;
    result.coefficients = c.value;
    result.force = c.value * V2;
    // beta_w = direction - x6, so d/dx6 = -d/dbeta.
    result.d_pose.col(component::yaw) = -c.slope * V2;
    return result;
}

Mat6 wind_gust_density(const Vec6& coefficients,
                       double speed,
                       const env::Wind& wind,
                       double omega) {
    const double S_u = env::gust_density(wind, omega);
    return gust_force_factor * speed * speed * S_u * (coefficients * coefficients.transpose());
}

WindGustSpectra
wind_gust_spectra(const WindForce& mean, const env::Wind& wind, std::span<const double> omega) {
    WindGustSpectra result;
    result.omega.assign(omega.begin(), omega.end());
    result.density.reserve(omega.size());
    for (const double w : omega)
        result.density.push_back(wind_gust_density(mean.coefficients, mean.speed, wind, w));
    return result;
}

Mat6 wind_gust_covariance(const WindForce& mean, const env::Wind& wind) {
    return gust_force_factor * mean.speed * mean.speed * env::gust_variance(wind) *
           (mean.coefficients * mean.coefficients.transpose());
}

} // namespace hawser::loads
