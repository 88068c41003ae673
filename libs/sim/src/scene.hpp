#pragma once

#include <string>
#include <vector>

#include "geometry.hpp"
#include "pnlidar/sim/scenario.hpp"
#include "pnlidar/sim/simulator.hpp"

namespace pnlidar::sim::detail {

class MaterialTable {
 public:
  explicit MaterialTable(const std::vector<MaterialSpec>& scenario_materials);
  // Throws std::invalid_argument for a name that is neither built in nor in the scenario.
  Surface surface(const std::string& name, PointClass point_class,
                  std::uint16_t static_object) const;
  Surface surface(double reflectivity, PointClass point_class) const;

 private:
  std::vector<MaterialSpec> materials_;
};

// Everything that never moves. The floor (z = 0) and the ceiling are infinite planes that the
// ray caster handles directly; all else is in `primitives`.
struct StaticScene {
  std::vector<Primitive> primitives;
  std::vector<StaticObjectInfo> objects;  // objects[i] owns static_object id i + 1
  Surface floor;
  bool has_ceiling = false;
  double ceiling_z = 0.0;
  Surface ceiling;
};

// `people` are the expanded people: sitting ones get their chairs here.
StaticScene build_static_scene(const Scenario& scenario, const std::vector<PersonSpec>& people,
                               const MaterialTable& materials);

}  // namespace pnlidar::sim::detail
