// run_rtl_fidelity() in a build without the RTL (NF_BUILD_RTL=OFF): says so.

#include "apps/northfinder/input_error.hpp"
#include "apps/northfinder/rtl_fidelity.hpp"

namespace nf::app {

FirmwareRun run_rtl_fidelity(const ScenarioFile&, const RtlOptions&, const ProgressLine&) {
  throw InputError("", 0, "--fidelity", "rtl fidelity needs a build with the RTL (cmake -DNF_BUILD_RTL=ON)");
}

}  // namespace nf::app
