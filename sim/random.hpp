#pragma once
// Random numbers for the simulation: deterministic for a seed, fast, one independent stream per
// purpose (each gyro's white noise, its slow drift, its turn-on bias, the inclinometer, ...).
//
// Engine: Boost.Random's 64-bit Mersenne Twister (mt19937_64); normal deviates: Boost.Random's
// normal_distribution, a 128-layer ziggurat (Marsaglia and Tsang, with Boost's exact tail). It
// gives about 213 M deviates/s on one core here, against 68 M/s for libstdc++'s
// std::normal_distribution (polar method) on the same engine (bench/sim/bench_sim.cpp;
// docs/simulation.md has the figures).
// Boost's algorithm is fixed code, so a seed gives the same stream with every standard library.
//
// Streams: stream_seed(run_seed, id) mixes the run seed and a stream id through splitmix64, so
// streams of adjacent seeds or ids start from unrelated engine states.

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>
#include <cstdint>

namespace nf::sim {

// One step of Steele, Lea and Flood's splitmix64 (the seeding generator of xoshiro): advances
// `state` and returns the next output.
inline std::uint64_t splitmix64_next(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Seed of stream `stream_id` of a run seeded with `run_seed`.
inline std::uint64_t stream_seed(std::uint64_t run_seed, std::uint64_t stream_id) {
  std::uint64_t s = run_seed;
  const std::uint64_t a = splitmix64_next(s);
  std::uint64_t t = a ^ (stream_id * 0xD1B54A32D192ED03ULL);
  splitmix64_next(t);
  return splitmix64_next(t);
}

// Standard normal deviates N(0, 1) from one stream.
class NormalStream {
 public:
  explicit NormalStream(std::uint64_t seed) : engine_(seed) {}
  double operator()() { return normal_(engine_); }

 private:
  boost::random::mt19937_64 engine_;
  boost::random::normal_distribution<double> normal_;
};

// Stream ids of the simulation, in one place so that no two purposes share a stream.
namespace stream {
// Inside one GyroModel (seeded with its own seed).
inline constexpr std::uint64_t kGyroWhite = 1;
inline constexpr std::uint64_t kGyroSlow = 2;
inline constexpr std::uint64_t kGyroTurnOn = 3;
// Inside one SimulatedInstrument (seeded with the run seed).
inline constexpr std::uint64_t kGyroAxisBase = 100;  // + axis_index: the seed of that GyroModel
inline constexpr std::uint64_t kInclinometer = 200;
inline constexpr std::uint64_t kCompass = 201;
inline constexpr std::uint64_t kBaseDisturbance = 202;
inline constexpr std::uint64_t kEncoderNoise = 203;  // the motor drive's encoder ADC
inline constexpr std::uint64_t kFogDrop = 204;       // the plant's FOG frame losses (PlantFaults)
inline constexpr std::uint64_t kInitialDial = 205;   // where the dial rests at power-on
}  // namespace stream

}  // namespace nf::sim
