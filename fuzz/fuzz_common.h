// Helpers shared by the libFuzzer targets of fuzz/ (see fuzz/README.md).
//
// Policy of every target: the call under test may return, or throw the exception its header
// documents: auriga_trailers::ConfigError or laser_odom::ParamError, caught by their exact type.
// Inputs of code documented as throwing nothing (kinematics, limits) are decoded inside its
// preconditions, so nothing is caught there. Any other exception, a sanitizer report, or a
// violated property is a finding: the target prints what happened and calls abort() (an uncaught
// exception ends in std::terminate, an abort too), which libFuzzer records as a crash with the
// input that caused it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <typeinfo>

namespace fuzz {

/// Reports a finding and aborts (libFuzzer saves the input as crash-<sha1>).
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "\n==FUZZ FINDING== %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

/// Aborts with `what` unless `ok`.
inline void check(bool ok, const std::string& what) {
  if (!ok) fail(what);
}

/// An exception that the API does not document: a finding.
[[noreturn]] inline void undocumented(const std::exception& e, const char* call) {
  fail(std::string(call) + " threw an undocumented " + typeid(e).name() + ": " + e.what());
}

inline std::string num(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

/// A documented refusal (ConfigError, ParamError, ...): silent unless FUZZ_VERBOSE is set, which
/// is how to see why a seed or a reproducer is refused (FUZZ_VERBOSE=1 ./fuzz_x input).
inline void refused(const std::exception& e) {
  static const bool verbose = std::getenv("FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "refused (documented): %s\n", e.what());
}

/// Decodes fixed-size values from the fuzzer's bytes; past the end every value reads as zero
/// bytes, so that any input decodes to something.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}

  std::size_t remaining() const { return n_ - i_; }

  std::uint8_t u8() { return i_ < n_ ? p_[i_++] : 0; }

  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    return static_cast<std::uint16_t>(lo | (u8() << 8));
  }

  bool flag() { return u8() & 1; }

  /// A value in [lo, hi] on a 16-bit grid (both ends reachable).
  double range(double lo, double hi) { return lo + (hi - lo) * (u16() / 65535.0); }

  /// Any double, bit for bit (NaN, infinities and subnormals included).
  double raw() {
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k) bits |= static_cast<std::uint64_t>(u8()) << (8 * k);
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }

  /// The rest of the input as text.
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(p_ + i_), n_ - i_);
    i_ = n_;
    return s;
  }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t i_ = 0;
};

}  // namespace fuzz
