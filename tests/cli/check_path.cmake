# veer check-path: the example scenes, JSON output, exit codes and input errors.
veer_add_cli_test(check_path_plate ARGS check-path data/check_path/plate.yaml EXIT 1
  OUTPUT "collision: between waypoint 0 and 1 at t = 0\\.[0-9]+.*link left_(hand|wrist|lower_forearm).*checks: [0-9]+")
veer_add_cli_test(check_path_plate_json ARGS check-path data/check_path/plate.yaml --json EXIT 1
  OUTPUT "\"checks\":[0-9]+,.*\"collision\":\\{\"link\":\"left_[a-z_]+\",\"s\":0\\.[45][0-9]*,\"segment\":0,\"source\":\"[a-z_]+\",\"t\":0\\.[0-9]+,\"waypoint\":0\\}.*\"status\":\"collision\"")
veer_add_cli_test(check_path_fixed_coarse_tunnels ARGS check-path data/check_path/plate_fixed_coarse.yaml --json
  OUTPUT "\"checks\":4,.*\"method\":\"fixed\".*\"status\":\"free\"")
veer_add_cli_test(check_path_free ARGS check-path data/check_path/free.yaml OUTPUT "free: no collision")
veer_add_cli_test(check_path_cloud ARGS check-path data/check_path/cloud.yaml --json EXIT 1
  OUTPUT "\"obstacles\":1,.*\"status\":\"collision\"")

# Input errors: one line naming the file and the field, exit code 2. Scenes are written here.
set(scenes ${CMAKE_CURRENT_BINARY_DIR}/check_path_scenes)
set(head "robot: baxter_left\npath:\n  - [0, 0, 0, 0, 0, 0, 0]\n  - [0.5, 0, 0, 0, 0, 0, 0]\n")
set(box "obstacles:\n  shapes:\n    - {type: box, size: [0.1, 0.1, 0.1], pose: {position: [0.7, 0.7, 0.0]}}\n")
file(WRITE ${scenes}/short_waypoint.yaml "robot: baxter_left\npath:\n  - [0, 0, 0]\n${box}")
file(WRITE ${scenes}/unknown_robot.yaml "robot: puma\npath:\n  - [0, 0, 0]\n${box}")
file(WRITE ${scenes}/bad_shape.yaml "${head}obstacles:\n  shapes:\n    - {type: torus, radius: 1}\n")
file(WRITE ${scenes}/negative_radius.yaml "${head}obstacles:\n  shapes:\n    - {type: sphere, radius: -0.1}\n")
file(WRITE ${scenes}/text_number.yaml "${head}${box}check:\n  min_step: small\n")
file(WRITE ${scenes}/bad_method.yaml "${head}${box}check:\n  method: random\n")
file(WRITE ${scenes}/bad_start.yaml "${head}start: {segment: 3, t: 0}\n${box}")
file(WRITE ${scenes}/no_obstacles.yaml "${head}")
file(WRITE ${scenes}/unknown_field.yaml "${head}${box}speed: 3\n")
file(WRITE ${scenes}/missing_cloud.yaml "${head}obstacles:\n  cloud: {file: nowhere.pcd}\n")
file(WRITE ${scenes}/truncated.yaml "robot: baxter_left\npath: [[0, 0")
file(WRITE ${scenes}/urdf.yaml "robot: {urdf: ${VEER_SHARED_DATA_DIR}/robots/baxter.urdf, base: base, tip: left_hand}\npath:\n  - [-0.6, 0.0, 0.0, 0.3, 0.0, 0.3, 0.0]\n  - [0.6, 0.0, 0.0, 0.3, 0.0, 0.3, 0.0]\nobstacles:\n  resolution: 0.01\n  shapes:\n    - {type: box, size: [0.01, 0.2, 0.2], pose: {position: [0.745, 0.935, 0.095]}}\n")

veer_add_cli_test(check_path_urdf ARGS check-path ${scenes}/urdf.yaml --json EXIT 1 OUTPUT "\"status\":\"collision\"")
veer_add_cli_test(check_path_short_waypoint ARGS check-path ${scenes}/short_waypoint.yaml EXIT 2
  OUTPUT "short_waypoint.yaml: path\\[0\\]: 3 values, need 7")
veer_add_cli_test(check_path_unknown_robot ARGS check-path ${scenes}/unknown_robot.yaml EXIT 2
  OUTPUT "unknown_robot.yaml: robot: unknown built-in robot 'puma'")
veer_add_cli_test(check_path_bad_shape ARGS check-path ${scenes}/bad_shape.yaml EXIT 2
  OUTPUT "bad_shape.yaml: obstacles.shapes\\[0\\].type: unknown shape type 'torus'")
veer_add_cli_test(check_path_negative_radius ARGS check-path ${scenes}/negative_radius.yaml EXIT 2
  OUTPUT "negative_radius.yaml: obstacles.shapes\\[0\\].radius: must be positive")
veer_add_cli_test(check_path_text_number ARGS check-path ${scenes}/text_number.yaml EXIT 2
  OUTPUT "text_number.yaml: check.min_step: must be a number, got 'small'")
veer_add_cli_test(check_path_bad_method ARGS check-path ${scenes}/bad_method.yaml EXIT 2
  OUTPUT "bad_method.yaml: check.method: must be 'adaptive' or 'fixed'")
veer_add_cli_test(check_path_bad_start ARGS check-path ${scenes}/bad_start.yaml EXIT 2
  OUTPUT "bad_start.yaml: start.segment: must be a whole number in \\[0, 0\\]")
veer_add_cli_test(check_path_no_obstacles ARGS check-path ${scenes}/no_obstacles.yaml EXIT 2
  OUTPUT "no_obstacles.yaml: obstacles: missing")
veer_add_cli_test(check_path_unknown_field ARGS check-path ${scenes}/unknown_field.yaml EXIT 2
  OUTPUT "unknown_field.yaml: speed: unknown field")
veer_add_cli_test(check_path_missing_cloud ARGS check-path ${scenes}/missing_cloud.yaml EXIT 2
  OUTPUT "nowhere.pcd")
veer_add_cli_test(check_path_truncated ARGS check-path ${scenes}/truncated.yaml EXIT 2
  OUTPUT "truncated.yaml: not valid YAML")
veer_add_cli_test(check_path_missing_file ARGS check-path ${scenes}/does_not_exist.yaml EXIT 2
  OUTPUT "does_not_exist.yaml: cannot open")
veer_add_cli_test(check_path_no_scene ARGS check-path EXIT 2 OUTPUT "veer: error: .*scene")
