#pragma once

// A drawn frame kept on disk, so that it can be drawn again later without running the
// pipeline (`pnlidar view`): what the renderer drew (the Scene) and how (the Style). One file
// per frame: the line "pnlidar-bev-scene 1", a JSON line with everything but the points, then
// the points as little-endian float32 x y z. Framework-free.

#include <filesystem>
#include <string>

#include "bev_scene.h"

namespace pnlidar::bev {

struct SavedScene {
  Scene scene;
  Style style;
};

// Atomically (a temporary file renamed over it). Throws std::runtime_error naming the file.
void write_scene_file(const std::filesystem::path& file, const Scene& scene, const Style& style);
// Throws std::runtime_error "<file>: ..." for a file that is not one, cut short, or inconsistent.
SavedScene read_scene_file(const std::filesystem::path& file);

}  // namespace pnlidar::bev
