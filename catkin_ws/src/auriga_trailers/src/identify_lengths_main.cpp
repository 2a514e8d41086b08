// identify_lengths: reconstructs the unknown lengths of a two-trailer vehicle from published
// curvature limits (Auriga-alpha: Figure 3 of the paper is not available, Table 1 is).
//
//   rosrun auriga_trailers identify_lengths OFF_OFF.yaml [--targets FF,FB,OF,OB] [--starts N]
//
// Unknowns p = (Lh_0, L_1, Lh_1, L_2). The off/off vehicle is OFF_OFF.yaml with p; the off/on
// vehicle moves trailer 1's axle under its rear hitch: L_1' = L_1 + Lh_1, Lh_1' = 0, keeping the
// hitch-to-hitch length. Everything else (hitch limits, actuator, transient settings) is taken
// from the file. Targets are the four limits (off/off forward, backward, off/on forward,
// backward) [1/m], by default the paper's Table 1. The procedure minimises the RMS error of the
// four limits (both stages, computeLimits) with Nelder-Mead from several starts inside the box of
// plausible sizes for a 1.24 m robot, and prints the best point and its residuals.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <sstream>
#include <vector>

#include "auriga_trailers/curvature_limits.h"

namespace {

using Params = std::array<double, 4>;
using auriga_trailers::computeLimits;
using auriga_trailers::VehicleConfig;

struct Box {
  Params lo{0.3, 0.4, 0.1, 0.3};  // [m] plausible sizes, see the header comment
  Params hi{1.5, 2.5, 1.2, 2.5};
};

std::array<VehicleConfig, 2> vehicles(const VehicleConfig& base, const Params& p) {
  VehicleConfig off = base;
  off.tractor.hitch_offset = p[0];
  off.trailers[0].length = p[1];
  off.trailers[0].hitch_offset = p[2];
  off.trailers[1].length = p[3];
  VehicleConfig on = off;
  on.trailers[0].length = p[1] + p[2];
  on.trailers[0].hitch_offset = 0.0;
  return {off, on};
}

Params limits(const VehicleConfig& base, const Params& p) {
  const auto v = vehicles(base, p);
  const auto a = computeLimits(v[0]);
  const auto b = computeLimits(v[1]);
  return {a.forward.limit, a.backward.limit, b.forward.limit, b.backward.limit};
}

double cost(const VehicleConfig& base, const Box& box, const Params& p, const Params& target) {
  for (int i = 0; i < 4; ++i)
    if (p[i] < box.lo[i] || p[i] > box.hi[i]) return 1e3;
  const Params g = limits(base, p);
  double e = 0;
  for (int i = 0; i < 4; ++i) e += (g[i] - target[i]) * (g[i] - target[i]);
  return std::sqrt(e / 4);
}

/// Plain Nelder-Mead (reflection 1, expansion 2, contraction 0.5, shrink 0.5).
Params nelderMead(const std::function<double(const Params&)>& f, Params start, int iterations,
                  double* best_cost) {
  std::array<Params, 5> x;
  std::array<double, 5> fx;
  x.fill(start);
  for (int i = 0; i < 4; ++i) x[i + 1][i] *= 1.25;
  for (int i = 0; i < 5; ++i) fx[i] = f(x[i]);
  for (int it = 0; it < iterations; ++it) {
    std::array<int, 5> order{0, 1, 2, 3, 4};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return fx[a] < fx[b]; });
    const auto xs = x;
    const auto fs = fx;
    for (int i = 0; i < 5; ++i) {
      x[i] = xs[order[i]];
      fx[i] = fs[order[i]];
    }
    if (fx[4] - fx[0] < 1e-6) break;
    Params c{};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) c[j] += x[i][j] / 4;
    auto along = [&](double t) {
      Params r;
      for (int j = 0; j < 4; ++j) r[j] = c[j] + t * (x[4][j] - c[j]);
      return r;
    };
    const Params xr = along(-1);
    const double fr = f(xr);
    if (fr < fx[0]) {
      const Params xe = along(-2);
      const double fe = f(xe);
      x[4] = fe < fr ? xe : xr;
      fx[4] = std::min(fe, fr);
    } else if (fr < fx[3]) {
      x[4] = xr;
      fx[4] = fr;
    } else {
      const Params xc = along(0.5);
      const double fc = f(xc);
      if (fc < fx[4]) {
        x[4] = xc;
        fx[4] = fc;
      } else {
        for (int i = 1; i < 5; ++i) {
          for (int j = 0; j < 4; ++j) x[i][j] = x[0][j] + 0.5 * (x[i][j] - x[0][j]);
          fx[i] = f(x[i]);
        }
      }
    }
  }
  const int b = static_cast<int>(std::min_element(fx.begin(), fx.end()) - fx.begin());
  *best_cost = fx[b];
  return x[b];
}

}  // namespace

int main(int argc, char** argv) {
  const char* file = nullptr;
  Params target{0.44, 0.45, 0.46, 0.40};
  int starts = 6;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--targets") && i + 1 < argc) {
      std::stringstream s(argv[++i]);
      char comma;
      s >> target[0] >> comma >> target[1] >> comma >> target[2] >> comma >> target[3];
      if (!s) {
        std::cerr << "identify_lengths: --targets wants FF,FB,OF,OB in 1/m\n";
        return 2;
      }
    } else if (!std::strcmp(argv[i], "--starts") && i + 1 < argc) {
      starts = std::max(1, std::atoi(argv[++i]));
    } else if (argv[i][0] == '-') {
      std::cerr << "usage: identify_lengths OFF_OFF.yaml [--targets FF,FB,OF,OB] [--starts N]\n";
      return 2;
    } else {
      file = argv[i];
    }
  }
  if (!file) {
    std::cerr << "usage: identify_lengths OFF_OFF.yaml [--targets FF,FB,OF,OB] [--starts N]\n";
    return 2;
  }
  VehicleConfig base;
  try {
    base = auriga_trailers::loadVehicleConfig(file);
  } catch (const auriga_trailers::ConfigError& e) {
    std::cerr << "identify_lengths: " << e.what() << "\n";
    return 1;
  }
  if (base.trailers.size() != 2) {
    std::cerr << "identify_lengths: the base vehicle must have exactly two trailers\n";
    return 1;
  }
  const Box box;
  auto f = [&](const Params& p) { return cost(base, box, p, target); };
  // Starts spread over the box (deterministic), the base file's own lengths first.
  std::vector<Params> seeds{{base.tractor.hitch_offset, base.trailers[0].length,
                             base.trailers[0].hitch_offset, base.trailers[1].length}};
  for (int k = 1; k < starts; ++k) {
    Params p;
    for (int i = 0; i < 4; ++i) {
      const double u = std::fmod(0.5 + k * (0.618034 + 0.1 * i), 1.0);
      p[i] = box.lo[i] + (0.2 + 0.6 * u) * (box.hi[i] - box.lo[i]);
    }
    seeds.push_back(p);
  }
  Params best = seeds[0];
  double best_cost = 1e9;
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    double c;
    const Params p = nelderMead(f, seeds[k], 200, &c);
    std::printf("start %zu/%zu: rms %.4f  Lh0=%.3f L1=%.3f Lh1=%.3f L2=%.3f\n", k + 1, seeds.size(),
                c, p[0], p[1], p[2], p[3]);
    std::fflush(stdout);
    if (c < best_cost) {
      best_cost = c;
      best = p;
    }
  }
  const Params g = limits(base, best);
  const char* names[4] = {"off/off forward ", "off/off backward", "off/on forward  ",
                          "off/on backward "};
  std::printf("\nbest: Lh0=%.3f m, L1=%.3f m, Lh1=%.3f m, L2=%.3f m (off/on: L1'=%.3f m, Lh1'=0)\n",
              best[0], best[1], best[2], best[3], best[1] + best[2]);
  for (int i = 0; i < 4; ++i)
    std::printf("  %s limit %.4f  target %.4f  residual %+.4f 1/m\n", names[i], g[i], target[i],
                g[i] - target[i]);
  std::printf("  rms residual %.4f 1/m\n", best_cost);
  return 0;
}
