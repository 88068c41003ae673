#include "pnlidar/sim/frame.hpp"
#include "pnlidar/sim/scenario.hpp"
#include "pnlidar/sim/types.hpp"

namespace pnlidar::sim {

std::string_view to_string(PointClass point_class) {
  switch (point_class) {
    case PointClass::background: return "background";
    case PointClass::floor: return "floor";
    case PointClass::ceiling: return "ceiling";
    case PointClass::wall: return "wall";
    case PointClass::pillar: return "pillar";
    case PointClass::glass: return "glass";
    case PointClass::furniture: return "furniture";
    case PointClass::plant: return "plant";
    case PointClass::trolley: return "trolley";
    case PointClass::pedestrian: return "pedestrian";
  }
  return "unknown";
}

std::string_view to_string(ObjectClass object_class) {
  switch (object_class) {
    case ObjectClass::pedestrian: return "pedestrian";
    case ObjectClass::trolley: return "trolley";
  }
  return "unknown";
}

std::string_view to_string(PersonKind kind) {
  switch (kind) {
    case PersonKind::walker: return "walker";
    case PersonKind::child: return "child";
    case PersonKind::standing: return "standing";
    case PersonKind::sitting: return "sitting";
    case PersonKind::trolley_pusher: return "trolley_pusher";
  }
  return "unknown";
}

}  // namespace pnlidar::sim
