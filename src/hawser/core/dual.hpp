#pragma once
// Forward-mode automatic differentiation with a fixed number of directions. The line solvers
// evaluate their equations once with Dual<2> to get the exact Jacobian with respect to the two
// unknowns (horizontal and vertical tension), whatever regime the line is in.

#include <array>
#include <cmath>
#include <cstddef>

namespace hawser {

template <std::size_t N> struct Dual {
    double v = 0.0;            ///< value
    std::array<double, N> d{}; ///< derivatives along the N seed directions

    constexpr Dual() = default;
    constexpr Dual(double value) : v(value) {} // NOLINT: constants promote implicitly
    constexpr Dual(double value, std::size_t seed) : v(value) { d[seed] = 1.0; }

    constexpr Dual& operator+=(const Dual& o) {
        v += o.v;
        for (std::size_t i = 0; i < N; ++i)
            d[i] += o.d[i];
        return *this;
    }
    constexpr Dual& operator-=(const Dual& o) {
        v -= o.v;
        for (std::size_t i = 0; i < N; ++i)
            d[i] -= o.d[i];
        return *this;
    }
    constexpr Dual& operator*=(const Dual& o) {
        for (std::size_t i = 0; i < N; ++i)
            d[i] = d[i] * o.v + v * o.d[i];
        v *= o.v;
        return *this;
    }
    constexpr Dual& operator/=(const Dual& o) {
        const double inv = 1.0 / o.v;
        v *= inv;
        for (std::size_t i = 0; i < N; ++i)
            d[i] = (d[i] - v * o.d[i]) * inv;
        return *this;
    }
};

/// The value of a plain number or a dual number.
constexpr double value_of(double x) {
    return x;
}
template <std::size_t N> constexpr double value_of(const Dual<N>& x) {
    return x.v;
}

template <std::size_t N> constexpr Dual<N> operator-(Dual<N> a) {
    a.v = -a.v;
    for (auto& di : a.d)
        di = -di;
    return a;
}
template <std::size_t N> constexpr Dual<N> operator+(Dual<N> a, const Dual<N>& b) {
    return a += b;
}
template <std::size_t N> constexpr Dual<N> operator-(Dual<N> a, const Dual<N>& b) {
    return a -= b;
}
template <std::size_t N> constexpr Dual<N> operator*(Dual<N> a, const Dual<N>& b) {
    return a *= b;
}
template <std::size_t N> constexpr Dual<N> operator/(Dual<N> a, const Dual<N>& b) {
    return a /= b;
}
template <std::size_t N> constexpr Dual<N> operator+(Dual<N> a, double b) {
    a.v += b;
    return a;
}
template <std::size_t N> constexpr Dual<N> operator+(double a, Dual<N> b) {
    b.v += a;
    return b;
}
template <std::size_t N> constexpr Dual<N> operator-(Dual<N> a, double b) {
    a.v -= b;
    return a;
}
template <std::size_t N> constexpr Dual<N> operator-(double a, const Dual<N>& b) {
    return Dual<N>(a) - b;
}
template <std::size_t N> constexpr Dual<N> operator*(Dual<N> a, double b) {
    a.v *= b;
    for (auto& di : a.d)
        di *= b;
    return a;
}
template <std::size_t N> constexpr Dual<N> operator*(double a, Dual<N> b) {
    return b * a;
}
template <std::size_t N> constexpr Dual<N> operator/(Dual<N> a, double b) {
    return a * (1.0 / b);
}
template <std::size_t N> constexpr Dual<N> operator/(double a, const Dual<N>& b) {
    return Dual<N>(a) / b;
}

// Comparisons look at values only: branches of the physics are taken on values.
template <std::size_t N> constexpr bool operator<(const Dual<N>& a, const Dual<N>& b) {
    return a.v < b.v;
}
template <std::size_t N> constexpr bool operator>(const Dual<N>& a, const Dual<N>& b) {
    return a.v > b.v;
}
template <std::size_t N> constexpr bool operator<=(const Dual<N>& a, const Dual<N>& b) {
    return a.v <= b.v;
}
template <std::size_t N> constexpr bool operator>=(const Dual<N>& a, const Dual<N>& b) {
    return a.v >= b.v;
}

/// Applies the chain rule: result value f, derivative df/dx = slope.
template <std::size_t N> constexpr Dual<N> chain(const Dual<N>& x, double f, double slope) {
    Dual<N> r(f);
    for (std::size_t i = 0; i < N; ++i)
        r.d[i] = slope * x.d[i];
    return r;
}

template <std::size_t N> Dual<N> sqrt(const Dual<N>& x) {
    const double s = std::sqrt(x.v);
    return chain(x, s, 0.5 / s);
}
template <std::size_t N> Dual<N> asinh(const Dual<N>& x) {
    return chain(x, std::asinh(x.v), 1.0 / std::sqrt(1.0 + x.v * x.v));
}
template <std::size_t N> Dual<N> log(const Dual<N>& x) {
    return chain(x, std::log(x.v), 1.0 / x.v);
}
template <std::size_t N> Dual<N> log1p(const Dual<N>& x) {
    return chain(x, std::log1p(x.v), 1.0 / (1.0 + x.v));
}
template <std::size_t N> Dual<N> exp(const Dual<N>& x) {
    const double e = std::exp(x.v);
    return chain(x, e, e);
}
template <std::size_t N> Dual<N> abs(const Dual<N>& x) {
    return x.v < 0.0 ? -x : x;
}

} // namespace hawser
