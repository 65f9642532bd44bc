// The map as an MRPT 3D scene (`.3Dscene`, mrpt::opengl::COpenGLScene), for SceneViewer3D:
//  - object "map": the nodes at their poses in the map's (odometry) frame as spheres coloured
//    by place type (map_drawing.h, as in map.png), named "node N"; the edges as one set of
//    grey lines "edges"; the loop-closing edges as thick near-black lines "loop closures";
//    axes "axes" with a tick per metre;
//  - object "truth", when the trace has ground truth, beside the map (shifted along x past it,
//    since the two frames differ): the true trajectory "trajectory", each node at its places'
//    mean true position, named "node N", and the loop closures between those;
//  - a text label over each ("map (odometry frame)", "truth").
#pragma once

#include <string>
#include <vector>

#include "fp/slam/topo_map.h"
#include "fp/slam/topo_slam.h"

namespace fp {

/// The `.3Dscene` file of `map` and `trace`: the serialised scene, gzip (level 1), as
/// COpenGLScene::saveToFile writes it and loadFromFile / SceneViewer3D read it.
std::string MapSceneFile(const TopoMap& map, const std::vector<EventOutcome>& trace);

/// Writes MapSceneFile to `path` atomically (temp file + rename; every write, flush and close
/// checked). Throws fp::Error naming the path when it cannot be written.
void WriteMapScene(const std::string& path, const TopoMap& map,
                   const std::vector<EventOutcome>& trace);

}  // namespace fp
