#pragma once
// Basic types of libISPH: the scalar, the index type and a 2D (x, z) vector.

#include <cmath>
#include <cstdint>
#include <string>

namespace ISPH
{

using scalar = double;
using label = std::int64_t;
using word = std::string;

/// A 2D vector in the vertical plane: x horizontal, z up.
struct vector
{
    scalar x = 0;
    scalar z = 0;

    constexpr vector() = default;
    constexpr vector(scalar xx, scalar zz) : x(xx), z(zz) {}

    constexpr vector operator+(const vector& b) const { return {x + b.x, z + b.z}; }
    constexpr vector operator-(const vector& b) const { return {x - b.x, z - b.z}; }
    constexpr vector operator-() const { return {-x, -z}; }
    constexpr vector operator*(scalar s) const { return {x * s, z * s}; }
    constexpr vector operator/(scalar s) const { return {x / s, z / s}; }
    vector& operator+=(const vector& b)
    {
        x += b.x;
        z += b.z;
        return *this;
    }
    vector& operator-=(const vector& b)
    {
        x -= b.x;
        z -= b.z;
        return *this;
    }
    constexpr bool operator==(const vector& b) const { return x == b.x && z == b.z; }
    constexpr bool operator!=(const vector& b) const { return !(*this == b); }
};

inline constexpr vector operator*(scalar s, const vector& v)
{
    return v * s;
}
inline constexpr scalar dot(const vector& a, const vector& b)
{
    return a.x * b.x + a.z * b.z;
}
inline scalar mag(const vector& a)
{
    return std::sqrt(dot(a, a));
}
inline constexpr scalar magSqr(const vector& a)
{
    return dot(a, a);
}

constexpr scalar pi = 3.14159265358979323846;

} // namespace ISPH
