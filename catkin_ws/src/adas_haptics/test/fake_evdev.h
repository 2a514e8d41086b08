// Fake of the kernel's evdev interface for the driver tests (there is no /dev/input on the build
// machines): axis ranges and values (EVIOCGABS), button state (EVIOCGKEY), force-feedback
// capabilities, uploaded, played and removed effects, FF_GAIN/FF_AUTOCENTER, an event queue, and
// unplugging (ENODEV on the open file, ENOENT on open) and plugging back in (a new device).
//
// EvdevRecording replays event streams in the text format `evtest /dev/input/eventN` prints (its
// header of capabilities and axis ranges, then one "Event: time ..." line per event), so that a
// recording of a real device can be replayed as it is. Lines the kernel cannot show a reader are
// directives starting with "#!" at a time on the recording's clock:
//   #! <time> lost type 3 (EV_ABS), code 1 (ABS_Y), value 100   the device's state changes but the
//                                                              event never reaches the reader
//                                                              (it was in the overflowed queue)
//   #! <time> start                                            the replay's time 0, when the reader
//                                                              opens the device (default: the
//                                                              first event's time)
//   #! <time> unplug                                           the device goes away
//   #! <time> replug                                           it comes back (a new device)
// Other lines (comments, evtest's banner) are ignored.
#pragma once

#include <linux/input.h>
#include <sys/ioctl.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "adas_haptics/evdev_wheel.h"

namespace adas_haptics {
namespace test_support {

class FakeEvdev : public adas_haptics::EvdevIo {
 public:
  std::map<int, input_absinfo> abs;  // the axes and their present values
  std::set<int> keys_down;           // buttons held now
  std::vector<int> ff_bits;
  std::map<int, ff_effect> effects;  // by id, as the kernel keeps them
  std::vector<ff_effect> uploads;    // every EVIOCSFF in order
  std::vector<int> played, removed;
  std::vector<std::pair<int, int>> ff_writes;  // (FF_GAIN or FF_AUTOCENTER, value) in order
  int gain = 0x8000, autocenter = 0x4000;      // as a previous program may have left them
  std::deque<input_event> queue;
  bool exists = true;       // the device path is there
  int fail_upload_at = -1;  // the upload with this index (0 = first) fails with EIO
  int next_id = 0, opens = 0, closes = 0;

  int open(const std::string&, int) override {
    if (!exists) {
      errno = ENOENT;
      return -1;
    }
    ++opens;
    open_generation_ = generation_;
    queue.clear();  // a new client's buffer starts empty
    return 7;
  }
  int close(int) override {
    ++closes;
    return 0;
  }
  int ioctl(int, unsigned long req, void* arg) override {
    if (gone()) {
      errno = ENODEV;
      return -1;
    }
    if (req == EVIOCSFF) {
      if (static_cast<int>(uploads.size()) == fail_upload_at) {
        errno = EIO;
        return -1;
      }
      auto* e = static_cast<ff_effect*>(arg);
      if (e->id < 0) e->id = static_cast<std::int16_t>(next_id++);
      effects[e->id] = *e;
      uploads.push_back(*e);
      return 0;
    }
    if (req == EVIOCRMFF) {
      const int id = static_cast<int>(reinterpret_cast<long>(arg));
      effects.erase(id);
      removed.push_back(id);
      return 0;
    }
    if (_IOC_TYPE(req) != 'E') {
      errno = ENOTTY;
      return -1;
    }
    if (_IOC_NR(req) == _IOC_NR(EVIOCGBIT(EV_FF, 0))) {
      auto* bits = static_cast<unsigned char*>(arg);
      std::memset(bits, 0, _IOC_SIZE(req));
      for (int b : ff_bits) bits[b / 8] |= 1u << (b % 8);
      return 0;
    }
    if (_IOC_NR(req) == _IOC_NR(EVIOCGKEY(0))) {
      auto* bits = static_cast<unsigned char*>(arg);
      std::memset(bits, 0, _IOC_SIZE(req));
      for (int k : keys_down)
        if (k / 8 < static_cast<int>(_IOC_SIZE(req))) bits[k / 8] |= 1u << (k % 8);
      return 0;
    }
    if (_IOC_NR(req) >= _IOC_NR(EVIOCGABS(0)) && _IOC_NR(req) < _IOC_NR(EVIOCGABS(0)) + ABS_CNT) {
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
    if (gone()) {  // evdev: -ENODEV once the device is gone, whatever is still queued
      errno = ENODEV;
      return -1;
    }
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
    if (gone()) {
      errno = ENODEV;
      return -1;
    }
    const auto* ev = static_cast<const input_event*>(buf);
    if (ev->type == EV_FF && ev->code == FF_GAIN) {
      gain = ev->value;
      ff_writes.emplace_back(FF_GAIN, ev->value);
    } else if (ev->type == EV_FF && ev->code == FF_AUTOCENTER) {
      autocenter = ev->value;
      ff_writes.emplace_back(FF_AUTOCENTER, ev->value);
    } else if (ev->type == EV_FF && ev->value == 1) {
      played.push_back(ev->code);
    }
    return static_cast<ssize_t>(n);
  }

  /// The device generates an event: its state changes and the reader gets the event.
  void push(int type, int code, int value, double time = 0.0) {
    apply(type, code, value);
    input_event e{};
    e.input_event_sec = static_cast<long>(time);
    e.input_event_usec = static_cast<long>((time - static_cast<long>(time)) * 1e6);
    e.type = static_cast<std::uint16_t>(type);
    e.code = static_cast<std::uint16_t>(code);
    e.value = value;
    queue.push_back(e);
  }
  /// One frame: the events, then SYN_REPORT.
  void frame(std::initializer_list<std::array<int, 3>> events, double time = 0.0) {
    for (const auto& e : events) push(e[0], e[1], e[2], time);
    push(EV_SYN, SYN_REPORT, 0, time);
  }
  /// The device's state changes, but the reader never sees the event (lost in an overflow).
  void lose(int type, int code, int value) { apply(type, code, value); }
  /// The device goes away: the open file fails with ENODEV, the path is gone.
  void unplug() {
    exists = false;
    ++generation_;
    queue.clear();
    effects.clear();
  }
  /// A new device appears at the path: no effects, the kernel's defaults after probe (ff-memless
  /// full gain; hid-lg4ff turns autocentring off when it binds).
  void replug() {
    exists = true;
    next_id = 0;
    gain = 0xffff;
    autocenter = 0;
  }

 private:
  bool gone() const { return open_generation_ != generation_; }
  void apply(int type, int code, int value) {
    if (type == EV_ABS && abs.count(code)) abs[code].value = value;
    if (type == EV_KEY) {
      if (value)
        keys_down.insert(code);
      else
        keys_down.erase(code);
    }
  }
  int generation_ = 0, open_generation_ = 0;
};

/// An evtest-format recording replayed into a FakeEvdev on the recording's own clock.
class EvdevRecording {
 public:
  struct Item {
    enum Kind { kEvent, kLost, kUnplug, kReplug } kind = kEvent;
    double time = 0.0;  // [s] from the first event
    int type = 0, code = 0, value = 0;
  };
  std::string name;
  std::map<int, input_absinfo> abs;
  std::vector<int> ff_bits;
  std::vector<Item> items;

  static EvdevRecording load(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open recording");
    EvdevRecording r;
    std::string line;
    int header_type = -1, header_code = -1;
    double t0 = -1.0;
    auto rel = [&](double t) {
      if (t0 < 0) t0 = t;
      return t - t0;
    };
    while (std::getline(in, line)) {
      const std::size_t first = line.find_first_not_of(" \t");
      if (first == std::string::npos) continue;
      const std::string s = line.substr(first);
      if (s.rfind("Input device name:", 0) == 0) {
        const auto a = s.find('"'), b = s.rfind('"');
        if (a != std::string::npos && b > a) r.name = s.substr(a + 1, b - a - 1);
      } else if (s.rfind("Event type ", 0) == 0) {
        std::sscanf(s.c_str(), "Event type %d", &header_type);
      } else if (s.rfind("Event code ", 0) == 0) {
        std::sscanf(s.c_str(), "Event code %d", &header_code);
        if (header_type == EV_ABS) r.abs[header_code] = input_absinfo{};
        if (header_type == EV_FF) r.ff_bits.push_back(header_code);
      } else if (header_type == EV_ABS && r.abs.count(header_code) && absField(s, &r.abs)) {
        // "Value", "Min", "Max", "Fuzz", "Flat", "Resolution" of the current axis
        absField(s, &r.abs, header_code);
      } else if (s.rfind("Event: time ", 0) == 0) {
        Item it;
        double t = 0;
        std::sscanf(s.c_str(), "Event: time %lf", &t);
        it.time = rel(t);
        if (!parseEvent(s, &it)) throw std::runtime_error(path + ": cannot read '" + s + "'");
        r.items.push_back(it);
      } else if (s.rfind("#!", 0) == 0) {
        Item it;
        double t = 0;
        char word[32] = {};
        if (std::sscanf(s.c_str(), "#! %lf %31s", &t, word) != 2)
          throw std::runtime_error(path + ": cannot read directive '" + s + "'");
        const std::string w = word;
        if (w == "start") {
          if (t0 >= 0) throw std::runtime_error(path + ": 'start' after the first event");
          t0 = t;
          continue;
        }
        it.time = rel(t);
        if (w == "unplug") {
          it.kind = Item::kUnplug;
        } else if (w == "replug") {
          it.kind = Item::kReplug;
        } else if (w == "lost") {
          it.kind = Item::kLost;
          if (!parseEvent(s, &it)) throw std::runtime_error(path + ": cannot read '" + s + "'");
        } else {
          throw std::runtime_error(path + ": unknown directive '" + s + "'");
        }
        r.items.push_back(it);
      }
    }
    return r;
  }

  /// A fake device with the recording's axes (values as in its header) and force capabilities.
  FakeEvdev device() const {
    FakeEvdev d;
    d.abs = abs;
    d.ff_bits = ff_bits;
    return d;
  }
  /// Applies every item up to `t` [s from the first event]; returns how many were applied.
  std::size_t playUntil(double t, FakeEvdev& d) {
    std::size_t n = 0;
    while (next_ < items.size() && items[next_].time <= t + 1e-9) {
      const Item& it = items[next_++];
      ++n;
      switch (it.kind) {
        case Item::kEvent:
          d.push(it.type, it.code, it.value, it.time);
          break;
        case Item::kLost:
          d.lose(it.type, it.code, it.value);
          break;
        case Item::kUnplug:
          d.unplug();
          break;
        case Item::kReplug:
          d.replug();
          break;
      }
    }
    return n;
  }
  bool done() const { return next_ >= items.size(); }
  double duration() const { return items.empty() ? 0.0 : items.back().time; }

 private:
  static bool absField(const std::string& s, std::map<int, input_absinfo>* abs, int code = -1) {
    char key[16] = {};
    int v = 0;
    if (std::sscanf(s.c_str(), "%15s %d", key, &v) != 2) return false;
    const std::string k = key;
    if (k != "Value" && k != "Min" && k != "Max" && k != "Fuzz" && k != "Flat" && k != "Resolution")
      return false;
    if (code < 0) return true;
    input_absinfo& a = (*abs)[code];
    (k == "Value"  ? a.value
     : k == "Min"  ? a.minimum
     : k == "Max"  ? a.maximum
     : k == "Fuzz" ? a.fuzz
     : k == "Flat" ? a.flat
                   : a.resolution) = v;
    return true;
  }
  /// "... type 3 (EV_ABS), code 0 (ABS_X), value 32768" or a SYN line of evtest.
  static bool parseEvent(const std::string& s, Item* it) {
    if (s.find("SYN_REPORT") != std::string::npos && s.find("type ") == std::string::npos) {
      it->type = EV_SYN;
      it->code = SYN_REPORT;
      return true;
    }
    if (s.find("SYN_DROPPED") != std::string::npos && s.find("type ") == std::string::npos) {
      it->type = EV_SYN;
      it->code = SYN_DROPPED;
      return true;
    }
    const auto ty = s.find("type "), co = s.find("code "), va = s.find("value ");
    if (ty == std::string::npos || co == std::string::npos || va == std::string::npos) return false;
    it->type = std::atoi(s.c_str() + ty + 5);
    it->code = std::atoi(s.c_str() + co + 5);
    it->value = std::atoi(s.c_str() + va + 6);
    return true;
  }
  std::size_t next_ = 0;
};

}  // namespace test_support
}  // namespace adas_haptics
