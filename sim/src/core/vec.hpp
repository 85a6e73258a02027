// Vec<D>: the D-dimensional vector of positions and velocities (D = 2 disks, D = 3 spheres).
// Axis 0 = x (width), 1 = y (vertical, gravity along -y), 2 = z (depth).
#pragma once
#include <Eigen/Core>

namespace chute {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

// Volume of a grain of radius r: pi r^2 (disk) or 4/3 pi r^3 (sphere).
template <int D>
constexpr double grain_volume(double r) {
  if constexpr (D == 2)
    return 3.14159265358979323846 * r * r;
  else
    return 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
}

}  // namespace chute
