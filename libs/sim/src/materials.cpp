#include <array>

#include "pnlidar/sim/scenario.hpp"

namespace pnlidar::sim {
namespace {

// Rough diffuse reflectances in the near infrared (905 nm). Glass reflects little, lets
// most beams through and mirrors them away at grazing incidence; wire mesh and foliage
// let some beams through their gaps.
const std::array<MaterialSpec, 15> kBuiltinMaterials = {{
    {"concrete", 0.35, 0.0, 90.0},
    {"painted", 0.55, 0.0, 90.0},
    {"floor_tiles", 0.30, 0.0, 90.0},
    {"carpet", 0.15, 0.0, 90.0},
    {"wood", 0.40, 0.0, 90.0},
    {"metal", 0.25, 0.0, 90.0},
    {"wire_mesh", 0.40, 0.55, 90.0},
    {"plastic", 0.30, 0.0, 90.0},
    {"fabric", 0.20, 0.0, 90.0},
    {"foliage", 0.55, 0.30, 90.0},
    {"glass", 0.05, 0.80, 60.0},
    {"skin", 0.45, 0.0, 90.0},
    {"hair", 0.12, 0.0, 90.0},
    {"shoes", 0.10, 0.0, 90.0},
    {"clothing", 0.30, 0.0, 90.0},
}};

}  // namespace

std::span<const MaterialSpec> builtin_materials() { return kBuiltinMaterials; }

}  // namespace pnlidar::sim
