// How many laser features of a frame are found again in the next one: for consecutive frames
// moving little (less than max_move m and max_turn_deg, 0.25 m and 5° by default), each feature of
// frame k predicted into frame k+1 by the pose increment must have a feature of the same symbol in
// frame k+1 within 3° of bearing. Features that the move puts behind a front-only 180° laser (x <
// 0.2 m) are not counted. For the extraction tests on real data.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "fp/model/feature.h"
#include "fp/model/fingerprint.h"

namespace fp::test {

struct RefoundFigure {
  std::size_t pairs = 0;     ///< low-speed consecutive pairs
  std::size_t features = 0;  ///< features of the symbol tested
  double rate = 0.0;         ///< share re-found
};

RefoundFigure RefoundRate(const std::vector<std::vector<Feature>>& laser,
                          const std::vector<std::optional<Pose2D>>& poses, char symbol,
                          bool front_only, double max_move = 0.25, double max_turn_deg = 5.0);

}  // namespace fp::test
