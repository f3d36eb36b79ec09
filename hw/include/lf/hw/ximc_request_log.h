#pragma once
// Splits the bytes a host sent to an XIMC controller back into requests: what a test or the
// emulated rig reads to prove which targets really went out on the line (the safe range says
// none outside it ever does).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lf/hw/serial_port.h"

namespace lf::hw {

struct XimcSentRequest {
  std::string name;                       ///< the 4-letter command
  std::optional<std::int32_t> position;   ///< move / movr: the target or delta, full steps
  std::optional<std::uint32_t> speed;     ///< smov: steps/s
};

/// Parses requests in order; zero padding is skipped, and parsing stops at the first name it
/// does not know (anything after it cannot be framed).
std::vector<XimcSentRequest> split_ximc_requests(const Bytes& sent);

}  // namespace lf::hw
