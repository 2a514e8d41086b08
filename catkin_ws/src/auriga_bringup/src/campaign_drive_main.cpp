// campaign_drive [--no-timing] [FILE.jsonl ...]: runs drives of the validation campaign
// (campaign_drive.h), one JSON object per input line (standard input when no file is given;
// empty lines and lines starting with '#' are skipped), and prints one JSON result per line in the
// same order, as each drive ends. ROS-free. A line that is not a valid drive gives a result with
// "ok": false and the reason; the exit code is 0 unless an input file cannot be read (2) or the
// arguments are wrong (2). --no-timing leaves the CPU time out, so that the output of one input
// is the same text every time.
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "auriga_bringup/campaign_drive.h"

namespace {
void runStream(std::istream& in, bool timing) {
  namespace c = auriga_bringup::campaign;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos ||
        line[line.find_first_not_of(" \t")] == '#')
      continue;
    c::DriveResult r;
    try {
      r = c::runDrive(c::parseDriveSpec(line));
    } catch (const std::exception& e) {
      r.id = "line " + std::to_string(n);
      r.ok = false;
      r.outcome = "error";
      r.error = e.what();
    }
    std::cout << c::toJson(r, timing) << std::endl;
  }
}
}  // namespace

int main(int argc, char** argv) {
  bool timing = true;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-timing") {
      timing = false;
    } else if (a == "-h" || a == "--help" || (!a.empty() && a[0] == '-')) {
      std::cerr << "usage: campaign_drive [--no-timing] [FILE.jsonl ...]  (drives as JSON lines; "
                   "standard input without files)\n";
      return 2;
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) runStream(std::cin, timing);
  for (const auto& f : files) {
    std::ifstream in(f);
    if (!in) {
      std::cerr << "campaign_drive: cannot open " << f << "\n";
      return 2;
    }
    runStream(in, timing);
  }
  return 0;
}
