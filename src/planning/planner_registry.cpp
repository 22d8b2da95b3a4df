#include "planner_registry.hpp"

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>

#include <memory>

namespace veer::planning::detail {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// A planner whose own generator (OMPL's protected rng_) is seeded by the call.
template <class Planner>
class Seeded final : public Planner {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint32_t seed) : Planner(si) { this->rng_.setLocalSeed(seed); }
};

template <class Planner>
PlannerFactory seeded() {
  return
      [](const ob::SpaceInformationPtr& si, std::uint32_t seed) { return std::make_shared<Seeded<Planner>>(si, seed); };
}
template <class Planner>
PlannerFactory plain() {
  return [](const ob::SpaceInformationPtr& si, std::uint32_t) { return std::make_shared<Planner>(si); };
}

}  // namespace

const std::map<std::string, PlannerFactory>& planner_factories() {
  static const std::map<std::string, PlannerFactory> factories = {
      {"RRTConnect", seeded<og::RRTConnect>()},
      {"RRT", seeded<og::RRT>()},
      {"RRTstar", seeded<og::RRTstar>()},
      {"BiTRRT", plain<og::BiTRRT>()},
      {"LazyRRT", seeded<og::LazyRRT>()},
      {"PRM", seeded<og::PRM>()},
      {"LazyPRM", plain<og::LazyPRM>()},
      {"KPIECE1", seeded<og::KPIECE1>()},
      {"BKPIECE1", seeded<og::BKPIECE1>()},
      {"LBKPIECE1", seeded<og::LBKPIECE1>()},
      {"EST", seeded<og::EST>()},
      {"BiEST", seeded<og::BiEST>()},
      {"SBL", seeded<og::SBL>()},
  };
  return factories;
}

}  // namespace veer::planning::detail
