# veer simulate: closed-loop runs, reports, replays and the scenario suite (quick runs at a low resolution).
veer_add_cli_test(simulate_help ARGS simulate --help OUTPUT "--policy.*none: no avoidance")
veer_add_cli_test(simulate_avoids_by_default
                  ARGS simulate data/scenarios/near_miss.yaml --resolution 128x106 --duration 2 --no-timing
                  OUTPUT "near-miss: policy avoid")
veer_add_cli_test(simulate_baseline_default_demo
                  ARGS simulate --policy none --resolution 128x106 --duration 3 --report ${CMAKE_BINARY_DIR}/cli_simulate/report.json
                       --html ${CMAKE_BINARY_DIR}/cli_simulate/replay.html
                  OUTPUT "crossing-arm: policy none \\(NO AVOIDANCE.*collision: +YES.*report: .*replay: ")
veer_add_cli_test(simulate_scenario_file
                  ARGS simulate data/scenarios/near_miss.yaml --policy none --resolution 128x106 --duration 2 --no-timing
                  OUTPUT "near-miss: policy none.*collision: +none")
veer_add_cli_test(simulate_bad_scenario ARGS simulate data/scenarios/test/bad_joint_count.yaml --policy none EXIT 2
                  OUTPUT "veer: error: data/scenarios/test/bad_joint_count.yaml: start: 6 values, need 7")
veer_add_cli_test(simulate_missing_scenario ARGS simulate no/such.yaml --policy none EXIT 2
                  OUTPUT "veer: error: no/such.yaml: cannot open file")
veer_add_cli_test(simulate_unknown_policy ARGS simulate --policy magic EXIT 2 OUTPUT "unknown policy 'magic'")
veer_add_cli_test(simulate_bad_resolution ARGS simulate --policy none --resolution 12 EXIT 2 OUTPUT "--resolution")
veer_add_cli_test(simulate_suite_with_html ARGS simulate --policy none --suite data/scenarios --html x.html EXIT 2
                  OUTPUT "cannot be used with --suite")
veer_add_cli_test(simulate_suite
                  ARGS simulate --policy none --suite data/scenarios --resolution 128x106 --duration 1.5
                       --report ${CMAKE_BINARY_DIR}/cli_simulate/suite.json
                  OUTPUT "suite data/scenarios, policy none \\(NO AVOIDANCE.*crossing-arm.*two-hands.*report: ")
# A box before the lens hides most of the view while a forearm reaches into the sweep: the blind frames stop the arm
# (ground truth: no contact), and once the box is gone it goes around the forearm to the goal.
veer_add_cli_test(simulate_blinded_camera
                  ARGS simulate data/scenarios/blinded_camera.yaml --resolution 128x106 --no-timing
                  OUTPUT "blinded-camera: policy avoid.*collision: +none.*goal: +reached.*[1-9][0-9]* blind")
