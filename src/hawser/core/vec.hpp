#pragma once
// Small fixed-size vector and matrix types (Eigen).

#include <Eigen/Dense>

namespace hawser {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// c^T A c of a square matrix A, summed in place: Eigen's c.dot(A * c) of dynamic-size operands
/// allocates the product first, and this runs once per frequency of a response spectrum.
template <class Matrix, class Vector>
[[nodiscard]] double quadratic_form(const Eigen::MatrixBase<Matrix>& A,
                                    const Eigen::MatrixBase<Vector>& c) {
    double value = 0.0;
    for (Eigen::Index j = 0; j < c.size(); ++j) {
        double column = 0.0;
        for (Eigen::Index i = 0; i < c.size(); ++i)
            column += c(i) * A(i, j);
        value += c(j) * column;
    }
    return value;
}

} // namespace hawser
