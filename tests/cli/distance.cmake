# veer distance: shape files are written here at configure time.
set(shapes ${CMAKE_CURRENT_BINARY_DIR}/distance_shapes)
file(WRITE ${shapes}/sphere_a.json [=[{"type": "sphere", "radius": 0.25}]=])
file(WRITE ${shapes}/sphere_b.json [=[{"type": "sphere", "radius": 0.25, "pose": {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}}]=])
file(WRITE ${shapes}/cube.json [=[{"type": "convex", "points": [[0,0,0],[1,0,0],[0,1,0],[1,1,0],[0,0,1],[1,0,1],[0,1,1],[1,1,1],[0.5,0.5,0.5]]}]=])
file(WRITE ${shapes}/arm.json [=[{"type": "cylinder", "radius": 0.1, "length": 0.5, "pose": {"position": [2, 0.5, 0.5]}}]=])
file(WRITE ${shapes}/arm_lying.json [=[{"type": "cylinder", "radius": 0.1, "length": 0.5, "pose": {"position": [0.5, 0.5, 1.5], "rotation": [0.7071068, 0, 0, 0.7071068]}}]=])
file(WRITE ${shapes}/box_a.json [=[{"type": "box", "size": [0.2, 0.2, 0.2]}]=])
file(WRITE ${shapes}/box_b.json [=[{"type": "box", "size": [0.2, 0.2, 0.2], "pose": {"position": [0.15, 0, 0]}}]=])
file(WRITE ${shapes}/capsule.json [=[{"type": "capsule", "radius": 0.05, "length": 0.4, "pose": {"position": [0, 0, 1]}}]=])
file(WRITE ${shapes}/no_radius.json [=[{"type": "cylinder", "length": 0.5}]=])
file(WRITE ${shapes}/negative_radius.json [=[{"type": "sphere", "radius": -1}]=])
file(WRITE ${shapes}/text_radius.json [=[{"type": "sphere", "radius": "big"}]=])
file(WRITE ${shapes}/bad_type.json [=[{"type": "torus", "radius": 1}]=])
file(WRITE ${shapes}/bad_rotation.json [=[{"type": "sphere", "radius": 1, "pose": {"rotation": [0, 0, 0, 2]}}]=])
file(WRITE ${shapes}/short_position.json [=[{"type": "sphere", "radius": 1, "pose": {"position": [0, 0]}}]=])
file(WRITE ${shapes}/bad_point.json [=[{"type": "convex", "points": [[0, 0, 0], [1, 0]]}]=])
file(WRITE ${shapes}/huge_radius.json [=[{"type": "sphere", "radius": 1e999}]=])
file(WRITE ${shapes}/loose_rotation.json [=[{"type": "sphere", "radius": 1, "pose": {"rotation": [0, 0, 0, 1.0005]}}]=])
file(WRITE ${shapes}/truncated.json [=[{"type": "sphere", "rad]=])

veer_add_cli_test(distance_spheres ARGS distance ${shapes}/sphere_a.json ${shapes}/sphere_b.json
  OUTPUT "^\\{\"distance\":0\\.5,\"iterations\":[0-9]+,\"point_a\":\\[0\\.25,-?0\\.0,-?0\\.0\\],\"point_b\":\\[0\\.75,-?0\\.0,-?0\\.0\\],\"status\":\"separated\"\\}")
veer_add_cli_test(distance_cylinder_hull ARGS distance ${shapes}/arm.json ${shapes}/cube.json
  OUTPUT "\"distance\":0\\.(9|89999999)[0-9]*,.*\"status\":\"separated\"")
veer_add_cli_test(distance_rotated_cylinder ARGS distance ${shapes}/cube.json ${shapes}/arm_lying.json
  OUTPUT "\"distance\":0\\.(4|39999999)[0-9]*,.*\"status\":\"separated\"")
veer_add_cli_test(distance_penetrating_boxes ARGS distance ${shapes}/box_a.json ${shapes}/box_b.json
  OUTPUT "\"distance\":-0\\.0(5|4999999)[0-9]*,.*\"status\":\"penetrating\"")
veer_add_cli_test(distance_capsule_sphere ARGS distance ${shapes}/capsule.json ${shapes}/sphere_a.json
  OUTPUT "\"distance\":0\\.(5|4999999)[0-9]*,")
veer_add_cli_test(distance_missing_field ARGS distance ${shapes}/no_radius.json ${shapes}/sphere_a.json
  EXIT 2 OUTPUT "no_radius.json: radius: missing")
veer_add_cli_test(distance_negative_radius ARGS distance ${shapes}/sphere_a.json ${shapes}/negative_radius.json
  EXIT 2 OUTPUT "negative_radius.json: radius: must be positive")
veer_add_cli_test(distance_text_radius ARGS distance ${shapes}/text_radius.json ${shapes}/sphere_a.json
  EXIT 2 OUTPUT "text_radius.json: radius: must be a number")
veer_add_cli_test(distance_unknown_type ARGS distance ${shapes}/bad_type.json ${shapes}/sphere_a.json
  EXIT 2 OUTPUT "bad_type.json: type: unknown shape type 'torus'")
veer_add_cli_test(distance_bad_rotation ARGS distance ${shapes}/bad_rotation.json ${shapes}/sphere_a.json
  EXIT 2 OUTPUT "bad_rotation.json: pose.rotation: must be a unit quaternion")
veer_add_cli_test(distance_short_position ARGS distance ${shapes}/short_position.json ${shapes}/sphere_a.json
  EXIT 2 OUTPUT "short_position.json: pose.position: 2 values, need 3")
veer_add_cli_test(distance_bad_point ARGS distance ${shapes}/bad_point.json ${shapes}/sphere_a.json
  EXIT 2 OUTPUT "bad_point.json: points\\[1\\]: 2 values, need 3")
veer_add_cli_test(distance_number_out_of_range ARGS distance ${shapes}/huge_radius.json ${shapes}/sphere_a.json
  EXIT 2 OUTPUT "veer: error: .*huge_radius.json: radius: must be a number, got '1e999'")
veer_add_cli_test(distance_rotation_off_by_more_than_1e-6 ARGS distance ${shapes}/loose_rotation.json ${shapes}/sphere_a.json
  EXIT 2 OUTPUT "loose_rotation.json: pose.rotation: must be a unit quaternion")
veer_add_cli_test(distance_truncated_file ARGS distance ${shapes}/truncated.json ${shapes}/sphere_a.json
  EXIT 2 OUTPUT "truncated.json: not valid JSON")
veer_add_cli_test(distance_missing_file ARGS distance ${shapes}/does_not_exist.json ${shapes}/sphere_a.json
  EXIT 2 OUTPUT "does_not_exist.json: cannot open")
veer_add_cli_test(distance_one_file ARGS distance ${shapes}/sphere_a.json EXIT 2 OUTPUT "veer: error: .*shapes")
