// libFuzzer target: laser_odom's YAML parameter loader (laser_odom/params.h), built from
// params.cpp alone (no MRPT: params.cpp needs only yaml-cpp).
//   loadParamsYaml(path) returns parameters with validate() empty, or throws ParamError (header).
// The loader takes a path only, so each input is written to a memfd and read back through
// /proc/self/fd/N (no file on disk, nothing to clean up). The memfd is created once.
#include <laser_odom/params.h>
#include <sys/mman.h>
#include <unistd.h>

#include "fuzz_common.h"

namespace {
int memfd() {
  static const int fd = memfd_create("fuzz_laser_odom_params", 0);
  return fd;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (memfd() < 0) fuzz::fail("memfd_create failed");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const int fd = memfd();
  if (ftruncate(fd, 0) != 0 || pwrite(fd, data, size, 0) != static_cast<ssize_t>(size))
    fuzz::fail("cannot write the memfd");
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  laser_odom::IcpOdometryParams p;
  try {
    p = laser_odom::loadParamsYaml(path);
  } catch (const laser_odom::ParamError& e) {
    fuzz::refused(e);
    return 0;
  } catch (const std::exception& e) {
    fuzz::undocumented(e, "loadParamsYaml");
  }
  const auto problems = laser_odom::validate(p);
  fuzz::check(problems.empty(), "loadParamsYaml returned invalid parameters: " +
                                    (problems.empty() ? std::string() : problems.front()));
  (void)laser_odom::describe(p);
  return 0;
}
