#include "testbench/common/options.hpp"

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace nf::tb {
namespace {

[[noreturn]] void usage(const char* argv0, const std::string& why) {
  std::cerr << argv0 << ": " << why << "\n"
            << "usage: " << argv0
            << " [--seed N] [--trace FILE.fst] [--trace-from CYCLE] [--samples N] [--quiet]"
               " [--inject-mismatch K]\n"
            << "environment: NF_SEED, NF_TRACE, NF_TRACE_FROM\n";
  std::exit(2);
}

std::uint64_t parse_u64(const char* argv0, const char* what, const char* text) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text, &end, 0);
  if (text[0] == '\0' || text[0] == '-' || end == nullptr || *end != '\0') {
    usage(argv0, std::string("bad value for ") + what + ": '" + text + "'");
  }
  return static_cast<std::uint64_t>(v);
}

}  // namespace

Options parse_options(int argc, char** argv, const char* name) {
  Options opt;
  const char* argv0 = argc > 0 ? argv[0] : name;
  if (const char* s = std::getenv("NF_SEED"); s != nullptr && *s != '\0') {
    opt.seed = parse_u64(argv0, "NF_SEED", s);
  }
  if (const char* s = std::getenv("NF_TRACE"); s != nullptr && *s != '\0') opt.trace_path = s;
  if (const char* s = std::getenv("NF_TRACE_FROM"); s != nullptr && *s != '\0') {
    opt.trace_from = parse_u64(argv0, "NF_TRACE_FROM", s);
  }
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    auto value = [&](const char* what) -> const char* {
      if (i + 1 >= argc) usage(argv0, std::string(what) + " needs a value");
      return argv[++i];
    };
    if (std::strcmp(a, "--seed") == 0) {
      opt.seed = parse_u64(argv0, "--seed", value("--seed"));
    } else if (std::strcmp(a, "--trace") == 0) {
      opt.trace_path = value("--trace");
    } else if (std::strcmp(a, "--trace-from") == 0) {
      opt.trace_from = parse_u64(argv0, "--trace-from", value("--trace-from"));
    } else if (std::strcmp(a, "--samples") == 0) {
      opt.samples = parse_u64(argv0, "--samples", value("--samples"));
    } else if (std::strcmp(a, "--inject-mismatch") == 0) {
      opt.inject_mismatch = parse_u64(argv0, "--inject-mismatch", value("--inject-mismatch"));
    } else if (std::strcmp(a, "--quiet") == 0) {
      opt.quiet = true;
    } else if (std::strcmp(a, "--help") == 0 || std::strcmp(a, "-h") == 0) {
      usage(argv0, "help");
    } else if (std::strncmp(a, "+verilator", 10) == 0) {
      // Verilator's own run-time options pass through (VerilatedContext::commandArgs).
    } else {
      usage(argv0, std::string("unknown argument '") + a + "'");
    }
  }
  std::cout << name << ": seed " << opt.seed << " (rerun: NF_SEED=" << opt.seed << " " << argv0 << ")\n";
  return opt;
}

}  // namespace nf::tb
