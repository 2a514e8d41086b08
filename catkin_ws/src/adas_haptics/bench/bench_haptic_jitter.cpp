// Haptic loop period jitter at 1 kHz (make bench): the evdev driver's loop as the HapticWheel
// nodelet runs it (poll + constant-force update, sleep_until the next period on the steady clock),
// against an in-memory device (no /dev/input here), for 3 s. Prints the period statistics.
#include <linux/input.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

#include "adas_haptics/evdev_wheel.h"

namespace {
/// A wheel that always reports a slowly turning axis and accepts every effect.
class MemoryWheel : public adas_haptics::EvdevIo {
 public:
  int open(const std::string&, int) override { return 3; }
  int close(int) override { return 0; }
  int ioctl(int, unsigned long req, void* arg) override {
    if (req == EVIOCSFF) {
      auto* e = static_cast<ff_effect*>(arg);
      if (e->id < 0) e->id = 0;
      return 0;
    }
    if (_IOC_NR(req) == _IOC_NR(EVIOCGBIT(EV_FF, 0))) {
      std::memset(arg, 0, _IOC_SIZE(req));
      static_cast<unsigned char*>(arg)[FF_CONSTANT / 8] |= 1u << (FF_CONSTANT % 8);
      return 0;
    }
    if (_IOC_NR(req) >= _IOC_NR(EVIOCGABS(0)) && _IOC_NR(req) < _IOC_NR(EVIOCGABS(0)) + ABS_CNT &&
        _IOC_SIZE(req) == sizeof(input_absinfo)) {
      *static_cast<input_absinfo*>(arg) = input_absinfo{0, 0, 65535, 0, 0, 0};
      return 0;
    }
    return 0;  // EVIOCRMFF and the rest: accepted
  }
  ssize_t read(int, void* buf, size_t) override {
    if (pending_ == 0) {
      errno = EAGAIN;
      return -1;
    }
    --pending_;
    input_event e[2]{};  // one frame: the axis, then SYN_REPORT
    e[0].type = EV_ABS;
    e[0].code = ABS_X;
    e[0].value = 32768 + (tick_++ % 2000) - 1000;
    e[1].type = EV_SYN;
    e[1].code = SYN_REPORT;
    std::memcpy(buf, e, sizeof e);
    return sizeof e;
  }
  ssize_t write(int, const void*, size_t n) override { return static_cast<ssize_t>(n); }
  void arm() { pending_ = 1; }

 private:
  int pending_ = 0;
  int tick_ = 0;
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1))];
}
}  // namespace

int main() {
  MemoryWheel io;
  adas_haptics::EvdevMapping m;
  m.ff_mode = adas_haptics::FfMode::kConstant;
  adas_haptics::EvdevWheel wheel(io, m, adas_haptics::WheelFeel{});
  wheel.open();
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::microseconds(1000);
  const int n = 3000;
  std::vector<double> periods;
  periods.reserve(n);
  auto next = clock::now();
  auto last = next;
  for (int k = 0; k < n; ++k) {
    io.arm();
    const double t = std::chrono::duration<double>(clock::now().time_since_epoch()).count();
    wheel.poll(t);
    wheel.updateForce();
    next += period;
    std::this_thread::sleep_until(next);
    const auto now = clock::now();
    if (k > 0) periods.push_back(std::chrono::duration<double, std::micro>(now - last).count());
    last = now;
  }
  std::vector<double> err;
  for (double p : periods) err.push_back(std::abs(p - 1000.0));
  std::printf("haptic loop at 1 kHz, %zu periods (poll + FF_CONSTANT update, sleep_until):\n",
              periods.size());
  std::printf("  period median %.1f us, p1 %.1f us, p99 %.1f us, max %.1f us\n",
              percentile(periods, 0.5), percentile(periods, 0.01), percentile(periods, 0.99),
              *std::max_element(periods.begin(), periods.end()));
  std::printf("  |jitter| median %.1f us, p99 %.1f us\n", percentile(err, 0.5),
              percentile(err, 0.99));
  return 0;
}
