#pragma once
// Internal to world/ and eval/: an Embree device with a committed scene of one triangle mesh,
// released together.
#include <embree3/rtcore.h>

#include "gridnbv/core/mesh.hpp"

namespace gridnbv {

struct EmbreeScene {
  EmbreeScene(const TriangleMesh& mesh, RTCBuildQuality quality);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
};

}  // namespace gridnbv
