#include "testbench/vp/sim_plant.hpp"

#include <cmath>
#include <stdexcept>

#include "dsp/math/earth.hpp"
#include "sim/attitude.hpp"
#include "sim/gyro_model.hpp"
#include "sim/inclinometer.hpp"
#include "sim/motor_drive.hpp"
#include "sim/random.hpp"

namespace nf::vp {

namespace {
constexpr double kPi = 3.14159265358979323846;

sim::GyroSpec gyro_spec(const std::string& name) {
  const auto spec = sim::gyro_preset(name);
  if (!spec) throw std::invalid_argument("vp: unknown gyro preset '" + name + "'");
  return *spec;
}
}  // namespace

struct SimPlant::Impl {
  explicit Impl(const SimPlantConfig& c)
      : gyro(gyro_spec(c.gyro), 1000.0, sim::stream_seed(c.seed, sim::stream::kGyroAxisBase + 1)),
        incl(sim::InclinometerSpec{}, sim::stream_seed(c.seed, sim::stream::kInclinometer)),
        compass_noise(sim::stream_seed(c.seed, sim::stream::kCompass)),
        encoder(sim::MotorDriveSpec::default_encoder(), sim::stream_seed(c.seed, sim::stream::kEncoderNoise)),
        motor(sim::MotorPlantSpec{}, c.initial_dial_rad) {
    // The Earth rate in body coordinates: the base is still.
    const Eigen::Vector3d w_nav = dsp::earth_rate_nav(c.latitude_rad);
    earth_body = sim::body_to_nav(c.heading_rad, c.pitch_rad, c.roll_rad).conjugate() * w_nav;
  }

  sim::GyroModel gyro;
  sim::Inclinometer incl;
  sim::NormalStream compass_noise;
  sim::EncoderSignal encoder;
  sim::MotorPlant motor;
  Eigen::Vector3d earth_body;
  std::uint8_t fog_counter = 0;
};

SimPlant::SimPlant(const SimPlantConfig& config) : config_(config), impl_(std::make_unique<Impl>(config)) {}
SimPlant::~SimPlant() = default;

sim::FogFrameValues SimPlant::fog(double /*t_s*/) {
  // The FOG's axis is g_y, horizontal in the body: the dial's own rotation (about b_z) does not
  // reach it, only the Earth rate's projection at the dial angle does.
  const double truth = sim::gyro_axis_body(dsp::GyroAxis::Y, impl_->motor.dial_rad()).dot(impl_->earth_body);
  sim::FogFrameValues v;
  v.rate_radps = impl_->gyro.sample(truth, 0.0);
  v.counter = impl_->fog_counter++;
  return v;
}

sim::InclinometerFrameValues SimPlant::inclinometer(double /*t_s*/) {
  const auto r = impl_->incl.read(config_.pitch_rad, config_.roll_rad);
  sim::InclinometerFrameValues v;
  v.pitch_rad = r[0];
  v.roll_rad = r[1];
  return v;
}

PlantPort::CompassReading SimPlant::compass(double /*t_s*/) {
  const sim::CompassSpec spec;
  double h = config_.heading_rad + spec.bias_rad + spec.noise_rad * impl_->compass_noise();
  h = std::fmod(h, 2 * kPi);
  if (h < 0) h += 2 * kPi;
  return {h, config_.roll_rad, config_.pitch_rad};
}

PlantPort::GpsFix SimPlant::gps(double /*t_s*/) { return {config_.latitude_rad, config_.longitude_rad, true}; }

sim::EncoderSample SimPlant::encoder(double /*t_s*/) { return impl_->encoder.sample(impl_->motor.dial_rad()); }

bool SimPlant::encoder_index() const { return impl_->encoder.index_at(impl_->motor.dial_rad()); }

bool SimPlant::drive(const sim::BridgeWindow& window, double seconds) {
  // 10 substeps per window while anything moves or conducts, as sim/motor_drive does per period.
  const bool idle = window.a.high == 0 && window.a.low == 0 && window.b.high == 0 && window.b.low == 0 &&
                    impl_->motor.at_rest() && impl_->motor.current_a() == 0.0;
  return impl_->motor.advance(window, seconds, idle ? 1 : 10) >= 0.0;
}

bool SimPlant::over_current() const { return impl_->motor.over_current(); }

double SimPlant::true_dial_rad() const { return impl_->motor.dial_rad(); }

}  // namespace nf::vp
