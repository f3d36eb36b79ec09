#pragma once
// A stage driver as the real-time harness needs it: the device interface, plus the driver's own
// account of its link (why the last exchange failed) and of the targets its safe range clamped.
// The drivers stay plain lf::Axis implementations; this is the adapter the harness holds.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lf/hw/safe_range.h"
#include "lf/hw/ximc_axis.h"
#include "lf/hw/zaber_axis.h"
#include "lf/io/devices.h"

namespace lf::hw {

struct StageLink {
  Axis* axis = nullptr;
  std::string name;  ///< for messages, e.g. "Z stage (ximc on /dev/ttyUSB1)"
  /// nullopt while the last exchange went well, else what went wrong in words.
  std::function<std::optional<std::string>()> link_problem;
  /// Every target the safe range clamped so far, in order.
  std::function<const std::vector<ClampResult>&()> clamped;
};

inline StageLink stage_link(XimcAxis& axis, std::string name) {
  StageLink link;
  link.axis = &axis;
  link.name = std::move(name);
  link.link_problem = [&axis]() -> std::optional<std::string> {
    switch (axis.link_status()) {
      case XimcLinkStatus::kOk: return std::nullopt;
      case XimcLinkStatus::kNoReply: return "no reply (the controller stopped answering)";
      case XimcLinkStatus::kBadReply: return "unreadable reply (CRC or framing error)";
      case XimcLinkStatus::kDeviceError: return "the controller rejected a command (errc/errd/errv)";
    }
    return "unknown link status";
  };
  link.clamped = [&axis]() -> const std::vector<ClampResult>& { return axis.clamped_targets(); };
  return link;
}

inline StageLink stage_link(ZaberAxis& axis, std::string name) {
  StageLink link;
  link.axis = &axis;
  link.name = std::move(name);
  link.link_problem = [&axis]() -> std::optional<std::string> {
    switch (axis.link_status()) {
      case ZaberLinkStatus::kOk: return std::nullopt;
      case ZaberLinkStatus::kNoReply: return "no reply (the device stopped answering)";
      case ZaberLinkStatus::kBadReply: return "unreadable reply (checksum or framing error)";
      case ZaberLinkStatus::kRejected: return "the device rejected a command (RJ)";
    }
    return "unknown link status";
  };
  link.clamped = [&axis]() -> const std::vector<ClampResult>& { return axis.clamped_targets(); };
  return link;
}

}  // namespace lf::hw
