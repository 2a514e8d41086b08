// Fake of the kernel's evdev interface for the driver tests (there is no /dev/input on the build
// machines): axis ranges, force-feedback capabilities, uploaded and played effects, an event queue.
#pragma once

#include <linux/input.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <map>
#include <vector>

#include "adas_haptics/evdev_wheel.h"

namespace adas_haptics {
namespace test_support {

/// Fake of the kernel's evdev interface: axis ranges, force capabilities, uploaded effects.
class FakeEvdev : public adas_haptics::EvdevIo {
 public:
  std::map<int, input_absinfo> abs;
  std::vector<int> ff_bits;
  std::map<int, ff_effect> effects;  // by id, as the kernel keeps them
  std::vector<ff_effect> uploads;    // every EVIOCSFF in order
  std::vector<int> played;
  std::deque<input_event> queue;
  bool exists = true;
  int next_id = 0;

  int open(const std::string&, int) override {
    if (!exists) {
      errno = ENOENT;
      return -1;
    }
    return 7;
  }
  int close(int) override { return 0; }
  int ioctl(int, unsigned long req, void* arg) override {
    if (req == EVIOCSFF) {
      auto* e = static_cast<ff_effect*>(arg);
      if (e->id < 0) e->id = static_cast<std::int16_t>(next_id++);
      effects[e->id] = *e;
      uploads.push_back(*e);
      return 0;
    }
    if (req == EVIOCRMFF) return 0;
    if (_IOC_TYPE(req) == 'E' && _IOC_NR(req) == _IOC_NR(EVIOCGBIT(EV_FF, 0))) {
      auto* bits = static_cast<unsigned char*>(arg);
      std::memset(bits, 0, _IOC_SIZE(req));
      for (int b : ff_bits) bits[b / 8] |= 1u << (b % 8);
      return 0;
    }
    if (_IOC_TYPE(req) == 'E' && _IOC_NR(req) >= _IOC_NR(EVIOCGABS(0)) &&
        _IOC_NR(req) < _IOC_NR(EVIOCGABS(0)) + ABS_CNT) {
      const int code = _IOC_NR(req) - _IOC_NR(EVIOCGABS(0));
      if (!abs.count(code)) {
        errno = EINVAL;
        return -1;
      }
      *static_cast<input_absinfo*>(arg) = abs[code];
      return 0;
    }
    errno = ENOTTY;
    return -1;
  }
  ssize_t read(int, void* buf, size_t n) override {
    if (queue.empty()) {
      errno = EAGAIN;
      return -1;
    }
    std::size_t k = 0;
    auto* ev = static_cast<input_event*>(buf);
    while (!queue.empty() && (k + 1) * sizeof(input_event) <= n) {
      ev[k++] = queue.front();
      queue.pop_front();
    }
    return static_cast<ssize_t>(k * sizeof(input_event));
  }
  ssize_t write(int, const void* buf, size_t n) override {
    const auto* ev = static_cast<const input_event*>(buf);
    if (ev->type == EV_FF && ev->value == 1) played.push_back(ev->code);
    return static_cast<ssize_t>(n);
  }
  void push(int type, int code, int value) {
    input_event e{};
    e.type = static_cast<std::uint16_t>(type);
    e.code = static_cast<std::uint16_t>(code);
    e.value = value;
    queue.push_back(e);
  }
};

}  // namespace test_support
}  // namespace adas_haptics
