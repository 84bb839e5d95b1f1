// General solver: the model, hand-computed solutions, recovered biases and latitude, the
// covariance checked against an independent (finite-difference) Fisher information, and replay
// files (data/) whose committed answer must not change.
#include "dsp/northfinding/general_solver.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <Eigen/LU>

#include <gtest/gtest.h>

#include "dsp/math/earth.hpp"
#include "dsp/northfinding/detail/solver_model.hpp"
#include "tests/dsp/northfinding/solver_fixtures.hpp"
#include "tests/support/matrix_near.hpp"

namespace nf::dsp {
namespace {

using test::heading_error;
using test::kLatitude39;
using test::Truth;

constexpr double kLat60 = kPi / 3.0;
constexpr double kWN60 = 3.6460575e-5;  // we cos 60 deg
constexpr double kSigma = 1e-8;         // rad/s, about 0.002 deg/h

TEST(ModelRate, HandComputedReadings) {
  // Level, heading 90: b_y points east (reads 0), b_x south (reads -wN), b_z up (reads wU).
  EXPECT_NEAR(model_rate(GyroAxis::Y, kPi / 2, kLat60, 0.0, 0.0, 0.0), 0.0, 1e-20);
  EXPECT_NEAR(model_rate(GyroAxis::X, kPi / 2, kLat60, 0.0, 0.0, 0.0), -kWN60, 1e-20);
  EXPECT_NEAR(model_rate(GyroAxis::Z, kPi / 2, kLat60, 0.0, 0.0, 0.0), kEarthRateRadps * std::sqrt(3.0) / 2, 1e-19);
  // Heading 0, dial 90 CCW: g_y = -b_x points west, reads 0; dial 180: g_y points south, reads -wN.
  EXPECT_NEAR(model_rate(GyroAxis::Y, 0.0, kLat60, kPi / 2, 0.0, 0.0), 0.0, 1e-20);
  EXPECT_NEAR(model_rate(GyroAxis::Y, 0.0, kLat60, kPi, 0.0, 0.0), -kWN60, 1e-19);
  // Heading 0, dial 0, pitch 30: g_y = b_y raised 30 deg reads wN cos30 + wU sin30 = we sqrt(3)/2.
  EXPECT_NEAR(model_rate(GyroAxis::Y, 0.0, kLat60, 0.0, kPi / 6, 0.0), kEarthRateRadps * std::sqrt(3.0) / 2, 1e-19);
  // Level, dial eta: wN cos(K - eta) (DESIGN.md).
  EXPECT_NEAR(model_rate(GyroAxis::Y, 1.0, kLat60, 0.3, 0.0, 0.0), kWN60 * std::cos(0.7), 1e-19);
}

TEST(ModelRate, FactorsIntoTiltRowTimesLevelEarthRate) {
  // The solver's rows use C_n^b(K, theta, psi) = C_n^b(0, theta, psi) C_n^b(K, 0, 0).
  for (double k : {0.2, 2.5, 4.0})
    for (double pitch : {-0.2, 0.05})
      for (double roll : {-0.1, 0.25})
        for (GyroAxis a : kAllGyroAxes) {
          const Eigen::RowVector3d r = gyro_axis_in_body(a, 0.7).transpose() * dcm_nav_to_body(0.0, pitch, roll);
          EXPECT_NEAR(r.dot(detail::level_earth_rate(k, 0.6).w), model_rate(a, k, 0.6, 0.7, pitch, roll), 1e-19);
        }
}

TEST(GeneralSolver, HandComputedFourPositionsLevel) {
  // Latitude 60, heading 30, dials 0/90/180/270, bias 1e-6: g_y = wN cos(30 - eta) + 1e-6.
  const double b = 1e-6;
  const double c30 = kWN60 * std::sqrt(3.0) / 2, s30 = kWN60 / 2;
  std::vector<PositionMeasurement> pos(4);
  const std::array<double, 4> rates{c30 + b, s30 + b, -c30 + b, -s30 + b};  // cos30, cos(-60), cos(-150), cos(-240)
  for (int i = 0; i < 4; ++i) {
    pos[static_cast<std::size_t>(i)].dial_rad = i * kPi / 2;
    pos[static_cast<std::size_t>(i)].rate_radps[1] = rates[static_cast<std::size_t>(i)];
    pos[static_cast<std::size_t>(i)].sigma_radps[1] = kSigma;
  }
  const Expected<Solution> s = solve_heading(pos, test::known_latitude(kLat60));
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_NEAR(s->heading_rad, deg_to_rad(30.0), 1e-12);
  EXPECT_NEAR(*s->bias_radps[1], b, 1e-18);
  // Closed form: four equally spaced dials, sigma_K = sigma / (wN sqrt(2)).
  EXPECT_NEAR(s->sigma_heading_rad, kSigma / (kWN60 * std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(*s->sigma_bias_radps[1], kSigma / 2.0, 1e-20);
  EXPECT_EQ(s->dof, 2);
  EXPECT_EQ(s->positions_used, 4);
  EXPECT_EQ(s->measurements_used, 4);
  EXPECT_NEAR(s->chi2, 0.0, 1e-12);
  EXPECT_FALSE(s->ambiguity_resolved);
  EXPECT_EQ(s->parameter_names, (std::vector<std::string>{"heading", "bias_y"}));
}

TEST(GeneralSolver, HandComputedTwoPositionSigma) {
  // Two positions, a = K - eta1: w1 - w2 = 2 wN cos(a), so sigma_K = sqrt(2) sigma / (2 wN |sin a|).
  const double k = deg_to_rad(50.0);
  SolverOptions o = test::known_latitude(kLat60);
  o.coarse_heading_rad = k;
  const Expected<Solution> s =
      solve_heading(test::make_positions(Truth{k, 0, 0, kLat60}, {0.0, kPi}, {GyroAxis::Y}, kSigma), o);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_NEAR(s->heading_rad, k, 1e-12);
  EXPECT_NEAR(s->sigma_heading_rad, std::sqrt(2.0) * kSigma / (2 * kWN60 * std::sin(k)), 1e-12);
  EXPECT_EQ(s->dof, 0);
}

TEST(GeneralSolver, RecoversBiasesOfEveryAxis) {
  Truth t{deg_to_rad(123.0), deg_to_rad(4.0), deg_to_rad(-3.0), kLatitude39, {2e-6, -7e-7, 4.4e-6}};
  const auto pos =
      test::make_positions(t, test::equally_spaced_dials(4, 0.01), {GyroAxis::X, GyroAxis::Y, GyroAxis::Z}, kSigma);
  const Expected<Solution> s = solve_heading(pos, test::known_latitude(kLatitude39));
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_NEAR(heading_error(s->heading_rad, t.heading_rad), 0.0, 1e-10);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(*s->bias_radps[static_cast<std::size_t>(a)], t.bias_radps[static_cast<std::size_t>(a)], 1e-15);
  EXPECT_EQ(s->parameter_names, (std::vector<std::string>{"heading", "bias_x", "bias_y", "bias_z"}));
  EXPECT_NEAR(s->residual_rms_radps, 0.0, 1e-15);
}

TEST(GeneralSolver, UseAxesSelectsTheAxesFitted) {
  Truth t{deg_to_rad(10.0)};
  const auto pos = test::make_positions(t, test::equally_spaced_dials(4), {GyroAxis::X, GyroAxis::Y}, kSigma);
  SolverOptions o = test::known_latitude(kLatitude39);
  o.use_axes = {false, true, false};
  const Expected<Solution> s = solve_heading(pos, o);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->bias_radps[0].has_value());
  EXPECT_TRUE(s->bias_radps[1].has_value());
  EXPECT_EQ(s->measurements_used, 4);
}

TEST(GeneralSolver, EstimatesLatitudeNoiseFree) {
  for (double lat_deg : {-62.0, -35.0, 12.0, 39.1, 70.0}) {
    Truth t{deg_to_rad(77.0), deg_to_rad(2.0), deg_to_rad(-1.0), deg_to_rad(lat_deg)};
    SolverOptions o;
    o.latitude_rad = deg_to_rad(lat_deg > 0 ? 45.0 : -45.0);  // a rough value: start and hemisphere
    o.estimate_latitude = true;
    const Expected<Solution> s =
        solve_heading(test::make_positions(t, test::equally_spaced_dials(8), {GyroAxis::Y}, kSigma), o);
    ASSERT_TRUE(s) << lat_deg << ": " << s.error().message;
    EXPECT_TRUE(s->latitude_estimated);
    EXPECT_NEAR(s->latitude_rad, t.latitude_rad, 1e-9) << lat_deg;
    EXPECT_NEAR(heading_error(s->heading_rad, t.heading_rad), 0.0, 1e-10) << lat_deg;
    EXPECT_GT(s->sigma_latitude_rad, 0.0);
    EXPECT_EQ(s->parameter_names, (std::vector<std::string>{"heading", "latitude", "bias_y"}));
  }
}

TEST(GeneralSolver, DefaultArwGivesTheSigmaOfMeansWithoutOne) {
  Truth t{deg_to_rad(40.0)};
  auto pos = test::make_positions(t, test::equally_spaced_dials(4), {GyroAxis::Y}, kSigma, 100.0);
  for (auto& p : pos) p.sigma_radps[1].reset();
  SolverOptions o = test::known_latitude(kLatitude39);
  o.default_arw_radprs = 1e-7;  // sigma of each mean = 1e-7 / sqrt(100 s) = 1e-8
  const Expected<Solution> s = solve_heading(pos, o);
  ASSERT_TRUE(s);
  const double wn = kEarthRateRadps * std::cos(kLatitude39);
  EXPECT_NEAR(s->sigma_heading_rad, 1e-8 / (wn * std::sqrt(2.0)), 1e-12);
}

// Fisher information built here independently: central differences of model_rate.
Eigen::MatrixXd finite_difference_fisher(const std::vector<PositionMeasurement>& pos, const Truth& t, bool with_lat) {
  const int n_par = with_lat ? 3 : 2;
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(n_par, n_par);
  const double h = 1e-6;
  for (const PositionMeasurement& p : pos) {
    const auto rate = [&](double k, double lat) {
      return model_rate(GyroAxis::Y, k, lat, p.dial_rad, p.pitch_rad, p.roll_rad);
    };
    Eigen::VectorXd j(n_par);
    j[0] = (rate(t.heading_rad + h, t.latitude_rad) - rate(t.heading_rad - h, t.latitude_rad)) / (2 * h);
    if (with_lat) j[1] = (rate(t.heading_rad, t.latitude_rad + h) - rate(t.heading_rad, t.latitude_rad - h)) / (2 * h);
    j[n_par - 1] = 1.0;
    const double w = 1.0 / (*p.sigma_radps[1] * *p.sigma_radps[1]);
    f += w * j * j.transpose();
  }
  return f;
}

TEST(GeneralSolver, CovarianceIsTheInverseFisherInformationAtTheTruth) {
  for (bool with_lat : {false, true}) {
    Truth t{deg_to_rad(212.0), deg_to_rad(-6.0), deg_to_rad(9.0), kLatitude39};
    auto pos = test::make_positions(t, test::degrees_to_rad({0.01, 44.99, 90.02, 135.0, 180.0, 225.03, 269.98, 315.0}),
                                    {GyroAxis::Y}, kSigma);
    for (std::size_t i = 0; i < pos.size(); ++i) pos[i].sigma_radps[1] = kSigma * (1.0 + 0.1 * static_cast<double>(i));
    SolverOptions o = test::known_latitude(deg_to_rad(30.0));
    o.estimate_latitude = with_lat;
    if (!with_lat) o.latitude_rad = t.latitude_rad;
    const Expected<Solution> s = solve_heading(pos, o);
    ASSERT_TRUE(s) << s.error().message;
    const Eigen::MatrixXd cov_fd = finite_difference_fisher(pos, t, with_lat).inverse();
    // Compared in correlation units: (C - C_fd)_ij / sqrt(C_fd_ii C_fd_jj).
    const Eigen::VectorXd inv_sd = cov_fd.diagonal().cwiseSqrt().cwiseInverse();
    EXPECT_MATRIX_NEAR(inv_sd.asDiagonal() * s->covariance * inv_sd.asDiagonal(),
                       inv_sd.asDiagonal() * cov_fd * inv_sd.asDiagonal(), 1e-6);
    const Expected<double> crb = cramer_rao_heading_sigma(pos, t.heading_rad, t.latitude_rad, o);
    ASSERT_TRUE(crb);
    EXPECT_NEAR(*crb / s->sigma_heading_rad, 1.0, 1e-9);
  }
}

TEST(CramerRao, IgnoresTheRatesAndRefusesWhatTheSolverRefuses) {
  Truth t{deg_to_rad(60.0)};
  auto pos = test::make_positions(t, test::equally_spaced_dials(4), {GyroAxis::Y}, kSigma);
  const double wn = kEarthRateRadps * std::cos(kLatitude39);
  for (auto& p : pos) p.rate_radps[1] = std::nan("");  // not used
  const Expected<double> crb =
      cramer_rao_heading_sigma(pos, t.heading_rad, kLatitude39, test::known_latitude(kLatitude39));
  ASSERT_TRUE(crb) << crb.error().message;
  EXPECT_NEAR(*crb, kSigma / (wn * std::sqrt(2.0)), 1e-12);
  EXPECT_EQ(cramer_rao_heading_sigma(pos, std::nan(""), kLatitude39, {}).error().field, "true_heading_rad");
  EXPECT_EQ(cramer_rao_heading_sigma(pos, 0.0, deg_to_rad(91.0), {}).error().field, "true_latitude_rad");
  pos[2].pitch_rad = deg_to_rad(20.0);
  EXPECT_EQ(cramer_rao_heading_sigma(pos, 0.0, kLatitude39, {}).error().field, "positions[2].pitch");
}

// --- Replay regression: committed position summaries and the answer the solver gave for them ---

struct Replay {
  std::vector<PositionMeasurement> positions;
  std::map<std::string, double> values;  // the 'key value' lines
};

std::optional<double> replay_number(const std::string& token) {
  if (token == "-") return std::nullopt;
  return std::stod(token);
}

// Reads data/<name> (format in the file's own header); fails the test on a malformed line.
Replay read_replay(const std::string& name) {
  const std::string path = std::string(NF_SOLVER_TEST_DATA_DIR) + "/" + name;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  Replay r;
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key != "position") {
      double v = 0.0;
      EXPECT_TRUE(static_cast<bool>(words >> v)) << path << ":" << line_no << ": no number after " << key;
      r.values[key] = v;
      continue;
    }
    std::vector<std::string> t;
    for (std::string w; words >> w;) t.push_back(w);
    EXPECT_EQ(t.size(), 10U) << path << ":" << line_no;
    if (t.size() != 10U) continue;
    PositionMeasurement p;
    p.dial_rad = deg_to_rad(std::stod(t[0]));
    p.pitch_rad = deg_to_rad(std::stod(t[1]));
    p.roll_rad = deg_to_rad(std::stod(t[2]));
    p.duration_s = std::stod(t[3]);
    for (std::size_t a = 0; a < 3; ++a) {
      if (const auto rate = replay_number(t[4 + a])) p.rate_radps[a] = dph_to_radps(*rate);
      if (const auto sigma = replay_number(t[7 + a])) p.sigma_radps[a] = dph_to_radps(*sigma);
    }
    r.positions.push_back(p);
  }
  return r;
}

void check_replay(const std::string& name, std::size_t n_positions) {
  const Replay r = read_replay(name);
  ASSERT_EQ(r.positions.size(), n_positions) << name;
  const auto value = [&](const char* key) {
    const auto it = r.values.find(key);
    EXPECT_NE(it, r.values.end()) << name << ": no " << key;
    return it == r.values.end() ? std::nan("") : it->second;
  };
  SolverOptions o;
  o.latitude_rad = deg_to_rad(value("latitude_deg"));
  o.estimate_latitude = value("estimate_latitude") != 0.0;
  o.coarse_heading_rad = deg_to_rad(value("coarse_heading_deg"));
  const Expected<Solution> s = solve_heading(r.positions, o);
  ASSERT_TRUE(s) << name << ": " << s.error().field << ": " << s.error().message;
  std::ostringstream got;
  got.precision(17);
  got << "expected_heading_deg " << rad_to_deg(s->heading_rad) << "\nexpected_sigma_arcsec "
      << rad_to_arcsec(s->sigma_heading_rad);
  if (o.estimate_latitude) got << "\nexpected_latitude_deg " << rad_to_deg(s->latitude_rad);
  const std::string answer = name + " now gives:\n" + got.str();
  // A changed answer fails: 1e-4 arcsec (5e-10 rad) leaves room for rounding across compilers and
  // optimisation levels, not for a change of the model, the weighting or the iteration.
  EXPECT_NEAR(rad_to_arcsec(heading_error(s->heading_rad, deg_to_rad(value("expected_heading_deg")))), 0.0, 1e-4)
      << answer;
  EXPECT_NEAR(rad_to_arcsec(s->sigma_heading_rad) / value("expected_sigma_arcsec"), 1.0, 1e-8) << answer;
  if (o.estimate_latitude) {
    EXPECT_NEAR((rad_to_deg(s->latitude_rad) - value("expected_latitude_deg")) * 3600.0, 0.0, 1e-4) << answer;
  }
  // And the committed answer is a good one: within 3 sigma of the simulation's truth.
  EXPECT_LT(std::abs(heading_error(s->heading_rad, deg_to_rad(value("truth_heading_deg")))), 3.0 * s->sigma_heading_rad)
      << name;
}

TEST(SolverReplay, TwoPositionsPaperTilt) { check_replay("replay_2pos_paper_tilt.txt", 2); }
TEST(SolverReplay, FourPositionsTilt) { check_replay("replay_4pos_tilt.txt", 4); }
TEST(SolverReplay, EightPositionsThreeAxesLatitudeEstimated) { check_replay("replay_8pos_xyz_latitude.txt", 8); }

}  // namespace
}  // namespace nf::dsp
