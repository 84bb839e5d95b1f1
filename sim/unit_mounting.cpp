#include "sim/unit_mounting.hpp"

#include <Eigen/Geometry>

#include "dsp/math/units.hpp"

namespace nf::sim {

UnitMounting UnitMounting::default_unit() {
  UnitMounting m;
  m.index_offset_rad = dsp::deg_to_rad(41.7);
  m.fog.in_plane_rad = dsp::arcsec_to_rad(95.0);
  m.fog.out_of_plane_rad = dsp::arcsec_to_rad(-140.0);
  m.fog_scale_factor_ppm = 60.0;
  return m;
}

Eigen::Vector3d sensitive_axis_in_gyro(const FogMounting& m, dsp::GyroAxis axis) {
  return Eigen::AngleAxisd(m.in_plane_rad, Eigen::Vector3d::UnitZ()) *
         (Eigen::AngleAxisd(m.out_of_plane_rad, Eigen::Vector3d::UnitX()) *
          Eigen::Vector3d::Unit(dsp::axis_index(axis)));
}

}  // namespace nf::sim
