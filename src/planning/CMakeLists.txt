# OMPL is used only inside src/planning (pimpl), so it is linked privately. omplConfig.cmake gives
# variables, not targets; link libompl by its full path so that the exported link interface of this
# static library names a file, not a target a consumer would have to recreate. libompl.so records
# its own dependencies (Boost), so the rest of OMPL_LIBRARIES is not needed.
find_package(ompl REQUIRED)
list(GET OMPL_LIBRARIES 0 VEER_OMPL_LIBRARY)

veer_add_layer(planning
  SOURCES
    joint_path.cpp
    time_parameterization.cpp
    motion_checker.cpp
    local_planner.cpp
    planner_registry.cpp
    local_goal.cpp
  PUBLIC_DEPS veer::collision veer::geometry
  PRIVATE_DEPS ${VEER_OMPL_LIBRARY})
target_include_directories(veer_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
