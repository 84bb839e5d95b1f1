// General solver refusals: every input it cannot answer for gives an Error naming the field at
// fault and the reason, and never a heading. Each case starts from a valid set (which solves) and
// breaks one thing.
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dsp/northfinding/general_solver.hpp"
#include "tests/dsp/northfinding/solver_fixtures.hpp"

namespace nf::dsp {
namespace {

using test::kLatitude39;
using test::Truth;

constexpr double kSigma = 1e-8;
const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

struct Input {
  std::vector<PositionMeasurement> positions;
  SolverOptions options;
};

// Four positions on g_y, tilted, known latitude, coarse heading: solves.
Input valid() {
  const Truth t{deg_to_rad(100.0), deg_to_rad(4.0), deg_to_rad(-3.0), kLatitude39, {0.0, 2e-6, 0.0}};
  Input in{test::make_positions(t, test::equally_spaced_dials(4), {GyroAxis::Y}, kSigma),
           test::known_latitude(kLatitude39)};
  in.options.coarse_heading_rad = deg_to_rad(98.0);
  return in;
}

struct Case {
  const char* name;
  std::function<void(Input&)> breaks;
  const char* field;
  const char* reason;  // a word or phrase the message must contain
  // cramer_rao_heading_sigma refuses it too (it ignores the rates, and at the given true heading
  // neither a two-fold ambiguity nor a north-south axis of the measured set is its concern).
  bool crb_refuses = true;
};

::testing::AssertionResult refused(const Expected<Solution>& s, const Case& c) {
  if (s.has_value())
    return ::testing::AssertionFailure() << c.name << ": solved (heading " << s->heading_rad
                                         << " rad) instead of refusing";
  if (s.error().field != c.field)
    return ::testing::AssertionFailure() << c.name << ": field '" << s.error().field << "' (" << s.error().message
                                         << "), expected '" << c.field << "'";
  if (s.error().message.find(c.reason) == std::string::npos)
    return ::testing::AssertionFailure() << c.name << ": message '" << s.error().message << "' does not say '"
                                         << c.reason << "'";
  return ::testing::AssertionSuccess();
}

void set_rate(Input& in, std::size_t i, double v) { in.positions[i].rate_radps[axis_index(GyroAxis::Y)] = v; }
void set_sigma(Input& in, std::size_t i, std::optional<double> v) {
  in.positions[i].sigma_radps[axis_index(GyroAxis::Y)] = v;
}

TEST(GeneralSolverRefusal, TheValidStartingPointSolves) {
  const Input in = valid();
  const Expected<Solution> s = solve_heading(in.positions, in.options);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_NEAR(wrap_pi(s->heading_rad - deg_to_rad(100.0)), 0.0, 1e-10);
}

const std::vector<Case> kCases{
    // Too few positions or means for the parameters.
    {"no positions", [](Input& in) { in.positions.clear(); }, "positions", "no positions"},
    {"one position", [](Input& in) { in.positions.resize(1); }, "positions", "cannot fit"},
    {"two positions, latitude estimated, none given",
     [](Input& in) {
       in.positions.resize(2);
       in.options.latitude_rad.reset();
     },
     "latitude_rad", "cannot fit"},
    {"use_axes selects an axis the positions lack",
     [](Input& in) {
       in.options.use_axes = {true, false, false};
     },
     "positions", "no mean"},
    {"use_axes empty",
     [](Input& in) {
       in.options.use_axes = {false, false, false};
     },
     "use_axes", "no gyro axis"},

    // Tilt beyond the compensable range.
    {"pitch beyond 15 deg", [](Input& in) { in.positions[2].pitch_rad = deg_to_rad(15.01); }, "positions[2].pitch",
     "beyond the compensable tilt"},
    {"roll beyond -15 deg", [](Input& in) { in.positions[3].roll_rad = deg_to_rad(-16.0); }, "positions[3].roll",
     "beyond the compensable tilt"},
    {"tilt beyond a tighter max_tilt_rad", [](Input& in) { in.options.max_tilt_rad = deg_to_rad(3.5); },
     "positions[0].pitch", "beyond the compensable tilt"},
    {"max_tilt_rad zero", [](Input& in) { in.options.max_tilt_rad = 0.0; }, "max_tilt_rad", "between 0 and 90"},
    {"max_tilt_rad NaN", [](Input& in) { in.options.max_tilt_rad = kNan; }, "max_tilt_rad", "between 0 and 90"},
    {"max_tilt_rad 90 deg", [](Input& in) { in.options.max_tilt_rad = kPi / 2; }, "max_tilt_rad", "between 0 and 90"},

    // Non-finite numbers.
    {"NaN dial", [](Input& in) { in.positions[1].dial_rad = kNan; }, "positions[1].dial", "not a finite number"},
    {"inf pitch", [](Input& in) { in.positions[0].pitch_rad = kInf; }, "positions[0].pitch", "not a finite number"},
    {"-inf roll", [](Input& in) { in.positions[2].roll_rad = -kInf; }, "positions[2].roll", "not a finite number"},
    {"NaN rate", [](Input& in) { set_rate(in, 3, kNan); }, "positions[3].rate.y", "not a finite number", false},
    {"inf rate", [](Input& in) { set_rate(in, 0, kInf); }, "positions[0].rate.y", "not a finite number", false},
    {"NaN sigma", [](Input& in) { set_sigma(in, 1, kNan); }, "positions[1].sigma.y", "positive finite"},
    {"zero sigma", [](Input& in) { set_sigma(in, 1, 0.0); }, "positions[1].sigma.y", "positive finite"},
    {"negative sigma", [](Input& in) { set_sigma(in, 2, -1e-8); }, "positions[2].sigma.y", "positive finite"},
    {"NaN coarse heading", [](Input& in) { in.options.coarse_heading_rad = kNan; }, "coarse_heading_rad",
     "not a finite number"},
    {"NaN latitude", [](Input& in) { in.options.latitude_rad = kNan; }, "latitude_rad", "not a finite number"},
    {"inf default_arw", [](Input& in) { in.options.default_arw_radprs = kInf; }, "default_arw_radprs",
     "positive finite"},

    // Impossible or unusable latitude.
    {"latitude 90 deg (pole)", [](Input& in) { in.options.latitude_rad = kPi / 2; }, "latitude_rad", "pole"},
    {"latitude -89.5 deg", [](Input& in) { in.options.latitude_rad = deg_to_rad(-89.5); }, "latitude_rad", "pole"},
    {"latitude 91 deg", [](Input& in) { in.options.latitude_rad = deg_to_rad(91.0); }, "latitude_rad", "impossible"},
    {"latitude -120 deg", [](Input& in) { in.options.latitude_rad = deg_to_rad(-120.0); }, "latitude_rad",
     "impossible"},

    // Missing sigma.
    {"no sigma and no default_arw", [](Input& in) { set_sigma(in, 2, std::nullopt); }, "positions[2].sigma.y",
     "no default_arw_radprs"},
    {"default_arw but no duration",
     [](Input& in) {
       set_sigma(in, 2, std::nullopt);
       in.options.default_arw_radprs = 1e-6;
       in.positions[2].duration_s = 0.0;
     },
     "positions[2].duration_s", "positive"},

    // Unobservable configurations.
    {"all positions at the same dial",
     [](Input& in) {
       for (PositionMeasurement& p : in.positions) p.dial_rad = deg_to_rad(30.0);
     },
     "positions", "do not separate the heading from the gyro bias"},
    {"two positions, sensitive axis north-south",
     [](Input& in) {
       // Heading 0 at dials 0 and 180: w1 - w2 = 2 wN cos(a) is flat in a at a = 0.
       Input two{test::make_positions(Truth{0.0, 0.0, 0.0, kLatitude39}, {0.0, kPi}, {GyroAxis::Y}, kSigma),
                 in.options};
       in = two;
     },
     "positions", "not determined", false},
    {"latitude estimated from two distinct dials",
     [](Input& in) {
       // 0, 180, 0, 180: only w(0) - w(180) = 2 wN cos(a), which cannot give both a and wN.
       for (std::size_t i = 0; i < in.positions.size(); ++i) in.positions[i].dial_rad = (i % 2) * kPi;
       in.options.latitude_rad.reset();
     },
     "latitude_rad", "do not observe the latitude"},
    {"latitude estimated (a start given) from two distinct dials",
     [](Input& in) {
       for (std::size_t i = 0; i < in.positions.size(); ++i) in.positions[i].dial_rad = (i % 2) * kPi;
       in.options.estimate_latitude = true;
     },
     "estimate_latitude", "solve with the latitude known"},
    {"two positions on one axis without a coarse heading",
     [](Input& in) {
       in.positions.resize(2);
       in.positions[1].dial_rad = kPi;
       in.options.coarse_heading_rad.reset();
     },
     "coarse_heading_rad", "two headings equally well", false},

    // Options.
    {"max_iterations 0", [](Input& in) { in.options.max_iterations = 0; }, "max_iterations", "at least 1"},
};

TEST(GeneralSolverRefusal, NamesTheFieldAndTheReasonAndGivesNoHeading) {
  for (const Case& c : kCases) {
    Input in = valid();
    c.breaks(in);
    EXPECT_TRUE(refused(solve_heading(in.positions, in.options), c));
  }
}

TEST(GeneralSolverRefusal, EstimatedLatitudeAtTheEquatorOnALevelBase) {
  // Level, g_y only: the readings depend on the latitude through wN = we cos(lat) alone, whose
  // derivative vanishes at the equator.
  const auto pos = test::make_positions(Truth{deg_to_rad(40.0), 0.0, 0.0, 0.0}, test::equally_spaced_dials(8),
                                        {GyroAxis::Y}, kSigma);
  SolverOptions o;
  const Expected<Solution> s = solve_heading(pos, o);
  ASSERT_FALSE(s.has_value());
  EXPECT_EQ(s.error().field, "latitude_rad");
}

TEST(GeneralSolverRefusal, EstimatedLatitudeBeyondTheInstrumentLimit) {
  // The truth at 89.6 N: the estimate lands beyond +-89 deg, where a heading has no meaning.
  const auto pos = test::make_positions(Truth{deg_to_rad(40.0), deg_to_rad(3.0), deg_to_rad(2.0), deg_to_rad(89.6)},
                                        test::equally_spaced_dials(8), {GyroAxis::X, GyroAxis::Y}, kSigma);
  SolverOptions o;
  o.latitude_rad = deg_to_rad(88.0);
  o.estimate_latitude = true;
  o.coarse_heading_rad = deg_to_rad(40.0);
  const Expected<Solution> s = solve_heading(pos, o);
  ASSERT_FALSE(s.has_value()) << "heading " << s->heading_rad << " latitude " << s->latitude_rad;
  EXPECT_EQ(s.error().field, "latitude_rad");
  EXPECT_NE(s.error().message.find("89"), std::string::npos) << s.error().message;
}

TEST(GeneralSolverRefusal, CramerRaoRefusesWhatTheSolverRefuses) {
  for (const Case& c : kCases) {
    Input in = valid();
    c.breaks(in);
    const Expected<Solution> s = solve_heading(in.positions, in.options);
    const Expected<double> crb = cramer_rao_heading_sigma(in.positions, deg_to_rad(100.0), kLatitude39, in.options);
    if (!c.crb_refuses) {
      EXPECT_TRUE(crb) << c.name << ": " << crb.error().message;
      continue;
    }
    ASSERT_FALSE(crb.has_value()) << c.name;
    EXPECT_EQ(crb.error().field, s.error().field) << c.name;
  }
}

}  // namespace
}  // namespace nf::dsp
