veer_add_layer(geometry
  SOURCES
    primitive_support.cpp
    convex_polytope.cpp
    cylinder_polytope_distance.cpp
    shape.cpp
    shape_bounds.cpp
    simplex.cpp
    segment_pair.cpp
    cylinder_step.cpp
    rim_exit.cpp
    triangle_closest_point.cpp
    distance.cpp
    point_containment.cpp
  PUBLIC_DEPS Eigen3::Eigen)
