#include "fdyn/control/elements.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdyn {

TransferFunction read_transfer_function(const ConfigNode& n) {
  n.expect_keys({"num", "den"});
  TransferFunction tf{n["num"].numbers(), n["den"].numbers()};
  try {
    tf.validate();
  } catch (const std::invalid_argument& e) {
    n.fail(std::string("a proper transfer function {num: [...], den: [...]} in descending powers of s (") +
           e.what() + ")");
  }
  return tf;
}

Discretization read_discretization(const ConfigNode& n) {
  return n.choice({"tustin", "zoh"}) == "zoh" ? Discretization::zoh : Discretization::tustin;
}


double saturate(double u, double lo, double hi) { return std::min(std::max(u, lo), hi); }

double dead_zone(double u, double w, double c) {
  const double e = u - c;
  if (e > w) return e - w;
  if (e < -w) return e + w;
  return 0.0;
}

double rate_limit(double u, double prev, double up, double down, double T) {
  return prev + std::clamp(u - prev, -down * T, up * T);
}

namespace {
// SplitMix64 finalizer (Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
// OOPSLA 2014): a bijective 64-bit mixer with full avalanche.
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double to_unit_open(std::uint64_t r) {  // (0, 1), 53 random bits
  return (static_cast<double>(r >> 11) + 0.5) * 0x1.0p-53;
}
}  // namespace

double counter_gaussian(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const std::uint64_t key = mix64(mix64(seed) ^ mix64(stream + 0x632BE59BD9B4E019ull));
  const std::uint64_t r1 = mix64(key ^ mix64(2 * index));
  const std::uint64_t r2 = mix64(key ^ mix64(2 * index + 1));
  const double u1 = to_unit_open(r1), u2 = to_unit_open(r2);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

// ---- actuator ----------------------------------------------------------------------------

void Actuator::validate() const {
  if (!(T1 > 0.0) || !(T2 > 0.0)) throw std::invalid_argument("actuator T1 and T2 must be positive");
  if (!(min < max)) throw std::invalid_argument("actuator min must be below max");
  if (!(rate_max > 0.0)) throw std::invalid_argument("actuator rate_max must be positive");
  if (!(dead_zone >= 0.0)) throw std::invalid_argument("actuator dead_zone must be >= 0");
}

void Actuator::derivatives(const double* x, double u, double* xdot) const {
  const double pos = x[0];
  const double rate = std::clamp(x[1], -rate_max, rate_max);
  const double u_eff = pos + fdyn::dead_zone(u - pos, dead_zone);
  double acc = (u_eff - pos - T1 * rate) / (T1 * T2);
  double pdot = rate;
  // rate limit: the rate does not grow beyond +-rate_max
  if ((rate >= rate_max && acc > 0.0) || (rate <= -rate_max && acc < 0.0)) acc = 0.0;
  // position limit: the surface stops at the stop; the rate decays to zero there
  if ((pos >= max && pdot > 0.0) || (pos <= min && pdot < 0.0)) {
    pdot = 0.0;
    acc = -rate / T2;  // rate relaxes to 0 at the stop (not seen by the position)
  } else if ((pos >= max && acc > 0.0 && rate >= 0.0) || (pos <= min && acc < 0.0 && rate <= 0.0)) {
    acc = 0.0;
  }
  xdot[0] = pdot;
  xdot[1] = acc;
}

void Actuator::clamp(double* x) const {
  x[1] = std::clamp(x[1], -rate_max, rate_max);
  if (x[0] >= max) {
    x[0] = max;
    x[1] = std::min(x[1], 0.0);
  } else if (x[0] <= min) {
    x[0] = min;
    x[1] = std::max(x[1], 0.0);
  }
}

DiscreteFilter Actuator::make_zoh(double T) const {
  // x = {pos, rate}: pos' = rate, rate' = (u - pos - T1 rate)/(T1 T2)
  // exp([[A, B], [0, 0]] T) = [[Ad, Bd], [0, 1]]
  Mat M = Mat::Zero(3, 3);
  M(0, 1) = T;
  M(1, 0) = -T / (T1 * T2);
  M(1, 1) = -T / T2;
  M(1, 2) = T / (T1 * T2);
  const Mat E = M.exp();
  Eigen::RowVectorXd C(2);
  C << 1.0, 0.0;
  return DiscreteFilter(E.topLeftCorner(2, 2), E.topRightCorner(2, 1), C, 0.0, T);
}

double Actuator::step(const DiscreteFilter& zoh, double u, double* x) const {
  const double T = zoh.period();
  const double pos0 = x[0];
  const double u_eff = pos0 + fdyn::dead_zone(u - pos0, dead_zone);
  zoh.step(u_eff, x);
  const double dmax = rate_max * T;
  x[1] = std::clamp(x[1], -rate_max, rate_max);
  if (std::abs(x[0] - pos0) > dmax) {  // rate-limited: moving at the limit rate
    x[0] = pos0 + std::copysign(dmax, x[0] - pos0);
    x[1] = std::copysign(rate_max, x[0] - pos0);
  }
  clamp(x);
  return x[0];
}

void Actuator::set_steady(double u, double* x) const {
  x[0] = std::clamp(u, min, max);
  x[1] = 0.0;
}

Actuator read_actuator(const ConfigNode& n, Dim d) {
  n.expect_keys({"T1", "T2", "min", "max", "rate_max", "dead_zone"});
  Actuator a;
  const Dim rate_dim = d == Dim::angle ? Dim::angular_rate : Dim::none;
  if (auto v = n.get("T1")) a.T1 = v->positive(Dim::time);
  if (auto v = n.get("T2")) a.T2 = v->positive(Dim::time);
  if (auto v = n.get("min")) a.min = v->number(d);
  if (auto v = n.get("max")) a.max = v->number(d);
  if (auto v = n.get("rate_max")) a.rate_max = v->positive(rate_dim);
  if (auto v = n.get("dead_zone")) a.dead_zone = v->non_negative(d);
  if (!(a.min < a.max)) n.fail("min below max");
  return a;
}

// ---- sensor -------------------------------------------------------------------------------

void Sensor::validate() const {
  if (!(delay >= 0.0)) throw std::invalid_argument("sensor delay must be >= 0");
  if (pade_order < 0 || pade_order > 2) throw std::invalid_argument("sensor pade_order must be 0, 1 or 2");
  if (!(noise_sigma >= 0.0)) throw std::invalid_argument("sensor noise_sigma must be >= 0");
}

TransferFunction Sensor::delay_tf() const {
  if (pade_order == 0 || delay == 0.0) return {{1.0}, {1.0}};
  return pade_delay_tf(delay, pade_order);
}

double Sensor::step(const DiscreteFilter& f, double u, std::uint64_t k, double* x) const {
  double y = f.step(u, x) + bias;
  if (noise_sigma > 0.0) y += noise_sigma * counter_gaussian(seed, stream, k);
  return y;
}

Sensor read_sensor(const ConfigNode& n, Dim d) {
  n.expect_keys({"delay", "pade_order", "bias", "noise_sigma", "seed"});
  Sensor s;
  if (auto v = n.get("delay")) s.delay = v->non_negative(Dim::time);
  if (auto v = n.get("pade_order")) s.pade_order = v->integer(0, 2);
  if (auto v = n.get("bias")) s.bias = v->number(d);
  if (auto v = n.get("noise_sigma")) s.noise_sigma = v->non_negative(d);
  if (auto v = n.get("seed")) s.seed = static_cast<std::uint64_t>(v->integer(0, 2147483647));
  return s;
}

}  // namespace fdyn
