#pragma once

#include "afsmc/plant_list.hpp"
#include "plants/ball_beam/plant.hpp"
#include "plants/cart_pole/plant.hpp"
#include "plants/reaction_wheel/plant.hpp"
#include "plants/remus100/plant.hpp"
#include "plants/tora/plant.hpp"

namespace afsmc {

//! Every plant a scenario can fly, in the order of the `plant` key's choices; the first is the
//! default. A plant is its folder plants/NAME/ (its description plant.hpp, its loop compiled
//! by run.cpp) and its line here, as a law is added to LawList.
using Plants = PlantList<plants::remus100::Remus100Plant, plants::ball_beam::BallBeamPlant,
                         plants::cart_pole::CartPolePlant, plants::tora::ToraPlant,
                         plants::reaction_wheel::ReactionWheelPlant>;

}  // namespace afsmc
