#pragma once
// A plain 2D vector for the hot path. Eigen is used where linear algebra is needed (fits);
// particle state stays in this trivially copyable value so records and snapshots are flat arrays.

#include <cmath>

namespace vg {

struct Vec2 {
    double x = 0.0;
    double y = 0.0;

    constexpr Vec2& operator+=(Vec2 o) {
        x += o.x;
        y += o.y;
        return *this;
    }
    constexpr Vec2& operator-=(Vec2 o) {
        x -= o.x;
        y -= o.y;
        return *this;
    }
    constexpr Vec2& operator*=(double s) {
        x *= s;
        y *= s;
        return *this;
    }
    friend constexpr bool operator==(Vec2, Vec2) = default;
};

// Minimum-image separation along a periodic axis of length l (|d| < 1.5 l assumed).
constexpr double min_image(double d, double l) {
    if (d > 0.5 * l) return d - l;
    if (d < -0.5 * l) return d + l;
    return d;
}

constexpr Vec2 operator+(Vec2 a, Vec2 b) {
    return {a.x + b.x, a.y + b.y};
}
constexpr Vec2 operator-(Vec2 a, Vec2 b) {
    return {a.x - b.x, a.y - b.y};
}
constexpr Vec2 operator-(Vec2 a) {
    return {-a.x, -a.y};
}
constexpr Vec2 operator*(double s, Vec2 a) {
    return {s * a.x, s * a.y};
}
constexpr Vec2 operator*(Vec2 a, double s) {
    return {s * a.x, s * a.y};
}
constexpr double dot(Vec2 a, Vec2 b) {
    return a.x * b.x + a.y * b.y;
}
// z component of the 3D cross product a x b.
constexpr double cross(Vec2 a, Vec2 b) {
    return a.x * b.y - a.y * b.x;
}
// (w z) x a for a scalar angular velocity w about z.
constexpr Vec2 cross(double w, Vec2 a) {
    return {-w * a.y, w * a.x};
}
constexpr double norm2(Vec2 a) {
    return dot(a, a);
}
inline double norm(Vec2 a) {
    return std::sqrt(dot(a, a));
}

}  // namespace vg
