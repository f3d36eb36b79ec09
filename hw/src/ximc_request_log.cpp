#include "lf/hw/ximc_request_log.h"

#include <string_view>

#include "lf/hw/byte_order.h"

namespace lf::hw {

std::vector<XimcSentRequest> split_ximc_requests(const Bytes& sent) {
  std::vector<XimcSentRequest> out;
  const std::span<const std::uint8_t> all(sent);
  std::size_t at = 0;
  while (at < sent.size()) {
    if (sent[at] == 0) {
      ++at;
      continue;
    }
    if (at + 4 > sent.size()) break;
    const std::string name(sent.begin() + static_cast<std::ptrdiff_t>(at),
                           sent.begin() + static_cast<std::ptrdiff_t>(at + 4));
    // Payload sizes of ximc_requests.h: move/movr 12, smov 24, the rest none; + 2 CRC bytes.
    std::size_t payload = 0;
    if (name == "move" || name == "movr") {
      payload = 12;
    } else if (name == "smov") {
      payload = 24;
    } else if (name != "stop" && name != "sstp" && name != "gpos" && name != "gets" &&
               name != "gmov" && name != "gser" && name != "gfwv" && name != "home" &&
               name != "zero") {
      break;
    }
    const std::size_t size = 4 + (payload ? payload + 2 : 0);
    if (at + size > sent.size()) break;
    XimcSentRequest r;
    r.name = name;
    if (payload == 12) r.position = read_le<std::int32_t>(all, at + 4);
    if (payload == 24) r.speed = read_le<std::uint32_t>(all, at + 4);
    out.push_back(std::move(r));
    at += size;
  }
  return out;
}

}  // namespace lf::hw
