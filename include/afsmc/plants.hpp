#pragma once

#include "afsmc/benchmarks/ball_beam_plant.hpp"
#include "afsmc/benchmarks/cart_pole_plant.hpp"
#include "afsmc/benchmarks/tora_plant.hpp"
#include "afsmc/plant_list.hpp"
#include "afsmc/remus/plant.hpp"

namespace afsmc {

//! Every plant a scenario can fly, in the order of the `plant` key's choices; the first is the
//! default. A plant is added here (and its run in src/runs/), as a law is added to LawList.
using Plants = PlantList<remus::Remus100Plant, benchmarks::BallBeamPlant, benchmarks::CartPolePlant,
                         benchmarks::ToraPlant>;

}  // namespace afsmc
