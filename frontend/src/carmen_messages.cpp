#include "bioloc/frontend/carmen_messages.hpp"

namespace bioloc::carmen {

std::string_view laserTypeName(LaserType type) {
  switch (type) {
    case LaserType::FLaser:
      return "FLASER";
    case LaserType::RLaser:
      return "RLASER";
    case LaserType::RobotLaser1:
      return "ROBOTLASER1";
  }
  return "ROBOTLASER1";
}

double ipcStamp(const Message& message) {
  return std::visit([](const auto& m) { return m.stamps.ipc; }, message);
}

}  // namespace bioloc::carmen
