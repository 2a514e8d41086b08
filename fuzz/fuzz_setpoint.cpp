// libFuzzer target: set-point propagation (auriga_trailers/kinematics.h: TrailerChain,
// SetpointPropagator).
//
// Input: a chain of 1..10 trailers (L_i in (0, 50] m, Lh_{i-1} = 0 on-axle or [0.01, 20] m, the
// ranges of the vehicle YAML), the on-axle gain k in (1, 100] (the YAML's range: the constructor
// refuses k <= 1, so no exception is expected and any is a finding), hitch angles in [-180, 180]
// deg, and a set-point of the last trailer with |v| <= 10 m/s, |w| <= 10 rad/s. For an on-axle
// hitch a flag may put beta_i at the steady angle beta_ref = atan(L_i g_i) of the set-point of unit
// i.
//
// Properties (a failure aborts):
//   1. every propagated twist is finite;
//   2. units[N] is the set-point, the return value is units[0], and propagate() without `units`
//      returns the same twist;
//   3. homogeneous in speed: the set-point scaled by 2 gives twists scaled by 2;
//   4. off-axle hitches are inverted exactly (header): TrailerChain::nextUnit (the physical
//      chain) applied to the propagated twist of unit i-1 gives back unit i's, and
//      previousUnit(nextUnit(x)) = x; an on-axle hitch at its steady angle also round-trips;
//   5. when every hitch is off-axle or on-axle at its steady angle, the tractor's twist driven
//      forward through the whole chain (TrailerChain::propagate) reproduces every unit's
//      set-point, within an error bound carried hitch by hitch.
#include <auriga_trailers/kinematics.h>

#include <vector>

#include "fuzz_common.h"

using namespace auriga_trailers;

namespace {

constexpr double kRel = 1e-9;  // relative tolerance of one hitch (double rounding is ~1e-16)

std::string str(const Twist2D& t) { return "(" + fuzz::num(t.v) + ", " + fuzz::num(t.w) + ")"; }

bool finite(const Twist2D& t) { return std::isfinite(t.v) && std::isfinite(t.w); }

/// Local tolerance of a forward step from `prev` (unit i-1) checked against `unit` (unit i).
void localTolerance(const Twist2D& prev, const Twist2D& unit, double l, double lh, double gain,
                    double* tol_v, double* tol_w) {
  const double scale = std::abs(prev.v) + lh * std::abs(prev.w) + std::abs(unit.v) +
                       l * std::abs(unit.w) + gain * std::abs(prev.v) * 4.0 + 1e-300;
  *tol_v = kRel * scale;
  *tol_w = kRel * scale / l;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Bytes in(data, size);
  const std::size_t n = 1 + in.u8() % 10;
  std::vector<double> lengths(n), offsets(n), beta(n);
  std::vector<bool> steady(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    lengths[i] = in.range(0.01, 50.0);
    const std::uint8_t kind = in.u8();
    offsets[i] = (kind & 1) ? 0.0 : in.range(0.01, 20.0);  // Lh_{i}: hitch i+1 on/off-axle
    steady[i] = (kind & 2) != 0;
    beta[i] = in.range(-M_PI, M_PI);
  }
  const double gain = 1.0 + 99.0 * ((in.u16() + 1.0) / 65536.0);  // (1, 100], never 1
  const Twist2D last{in.range(-10, 10), in.range(-10, 10)};

  const TrailerChain chain(lengths, offsets);
  const SetpointPropagator prop(chain, gain);

  // On-axle hitches flagged `steady` get beta_i = atan(L_i g_i) of unit i's set-point, found by
  // propagating the hitches behind them first (previousUnit, the propagator's own step).
  {
    Twist2D t = last;
    for (std::size_t i = n; i >= 1; --i) {
      if (chain.onAxle(i) && steady[i - 1] && t.v != 0.0)
        beta[i - 1] = std::atan(chain.length(i) * (t.w / t.v));
      else
        steady[i - 1] = false;
      t = SetpointPropagator::previousUnit(t, beta[i - 1], chain.length(i),
                                           chain.hitchOffset(i - 1), gain);
    }
  }

  std::vector<Twist2D> units(n + 1);
  const Twist2D tractor = prop.propagate(last, beta.data(), units.data());
  for (std::size_t u = 0; u <= n; ++u)
    fuzz::check(finite(units[u]), "unit " + std::to_string(u) + " twist not finite " +
                                      str(units[u]) + " for a finite in-range input");
  fuzz::check(units[n].v == last.v && units[n].w == last.w, "units[N] is not the set-point");
  fuzz::check(tractor.v == units[0].v && tractor.w == units[0].w, "return value != units[0]");
  const Twist2D again = prop.propagate(last, beta.data());
  fuzz::check(again.v == tractor.v && again.w == tractor.w,
              "propagate() without units differs: " + str(again) + " vs " + str(tractor));

  // 3. homogeneity in speed
  {
    std::vector<Twist2D> twice(n + 1);
    prop.propagate({2 * last.v, 2 * last.w}, beta.data(), twice.data());
    for (std::size_t u = 0; u <= n; ++u) {
      const double sv = 1e-12 * (std::abs(units[u].v) + 1e-300);
      const double sw = 1e-12 * (std::abs(units[u].w) + 1e-300);
      fuzz::check(std::abs(twice[u].v - 2 * units[u].v) <= 2 * sv &&
                      std::abs(twice[u].w - 2 * units[u].w) <= 2 * sw,
                  "not homogeneous in speed at unit " + std::to_string(u) + ": " + str(twice[u]) +
                      " vs 2 x " + str(units[u]));
    }
  }

  // 4. hitch by hitch round trips; 5. the whole chain forward with a carried error bound
  bool exact_chain = true;
  double ev = 0.0, ew = 0.0;  // error bounds of the forward twist of unit i-1
  std::vector<Twist2D> fwd(n + 1);
  chain.propagate(tractor, beta.data(), fwd.data());
  for (std::size_t i = 1; i <= n; ++i) {
    const double l = chain.length(i), lh = chain.hitchOffset(i - 1), b = beta[i - 1];
    const bool invertible = !chain.onAxle(i) || steady[i - 1];
    double tv, tw;
    localTolerance(units[i - 1], units[i], l, lh, chain.onAxle(i) ? gain / l : 0.0, &tv, &tw);
    if (invertible) {
      const Twist2D f = TrailerChain::nextUnit(units[i - 1], b, l, lh);
      fuzz::check(std::abs(f.v - units[i].v) <= tv && std::abs(f.w - units[i].w) <= tw,
                  "hitch " + std::to_string(i) + (chain.onAxle(i) ? " (on-axle, steady)" : "") +
                      ": backwards then forward gives " + str(f) + " instead of " + str(units[i]) +
                      " (L = " + fuzz::num(l) + ", Lh = " + fuzz::num(lh) +
                      ", beta = " + fuzz::num(b) + ")");
    }
    if (!chain.onAxle(i)) {
      const Twist2D back = SetpointPropagator::previousUnit(
          TrailerChain::nextUnit(units[i - 1], b, l, lh), b, l, lh, gain);
      double bv, bw;
      localTolerance(units[i - 1], units[i], l, lh, 0.0, &bv, &bw);
      const double back_w_tol = bv / lh;  // the inverse divides by Lh
      fuzz::check(std::abs(back.v - units[i - 1].v) <= bv &&
                      std::abs(back.w - units[i - 1].w) <= back_w_tol,
                  "hitch " + std::to_string(i) + ": forward then backwards gives " + str(back) +
                      " instead of " + str(units[i - 1]));
    }
    exact_chain = exact_chain && invertible;
    if (!exact_chain) continue;
    const double nev = ev + lh * ew + tv, new_ = (ev + lh * ew) / l + tw;
    ev = nev;
    ew = new_;
    fuzz::check(std::abs(fwd[i].v - units[i].v) <= ev && std::abs(fwd[i].w - units[i].w) <= ew,
                "chain forward from the propagated tractor twist: unit " + std::to_string(i) +
                    " is " + str(fwd[i]) + ", set-point " + str(units[i]) + " (bounds " +
                    fuzz::num(ev) + ", " + fuzz::num(ew) + ")");
  }
  return 0;
}
