#pragma once
// How one unit's encoder and FOG really sit in it: the installation errors that the factory
// calibration measures (docs/calibration.md). The firmware counts the dial from the encoder's
// index mark; the heading is that of the case's reference mark. So the plant has:
//   - the index offset: the dial angle of the index mark, counted from the reference (body y), the
//     boresight offset of the unit. The firmware must add it (its calibration) to every dial angle;
//   - the FOG's sensitive axis not exactly along g_y: rotated about g_z by `fog_in_plane_rad`
//     (counter-clockwise, as the dial: it adds to the index offset, so the calibration measures the
//     two as one dial offset) and tilted toward g_z by `fog_out_of_plane_rad` (about g_x: the axis
//     then also sees the rate about g_z = b_z, which is the same at every dial angle of a dwell, so
//     it enters as a bias of the run and the solver's bias takes it: it cannot move the heading, and
//     cannot be observed either);
//   - the FOG's scale-factor error of this unit (ppm), which replaces the gyro data sheet's figure.
// The defaults of the scenario files are default_unit(); perfect() has none of them.

#include <Eigen/Core>

#include "dsp/math/frames.hpp"

namespace nf::sim {

struct FogMounting {
  double in_plane_rad = 0.0;      // about g_z, counter-clockwise seen from above
  double out_of_plane_rad = 0.0;  // about g_x, the sensitive axis toward g_z
};

struct UnitMounting {
  double index_offset_rad = 0.0;
  FogMounting fog;
  double fog_scale_factor_ppm = 0.0;

  // The unit the README's main job, the shipped scenarios and the factory calibration file
  // (sim/calibration/factory.json) describe: index mark 41.7 deg from the reference mark, the FOG's
  // axis 95" in the plane and -140" out of it, scale factor +60 ppm.
  static UnitMounting default_unit();
  static UnitMounting perfect() { return UnitMounting{}; }
};

// The sensitive axis of gyro axis `axis` in gyro-frame coordinates: the nominal axis rotated by
// out_of_plane about g_x, then by in_plane about g_z.
Eigen::Vector3d sensitive_axis_in_gyro(const FogMounting& m, dsp::GyroAxis axis);

}  // namespace nf::sim
