# veer hull: obstacle clusters and hulls from a point cloud or depth image.
set(cloud "${VEER_SHARED_DATA_DIR}/clouds/five_people.pcd")
set(bad_dir "${CMAKE_CURRENT_BINARY_DIR}/hull_inputs")
file(MAKE_DIRECTORY "${bad_dir}")
file(WRITE "${bad_dir}/empty.pcd" "")
file(WRITE "${bad_dir}/truncated.pcd"
     "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nPOINTS 3\nDATA ascii\n1 2 3\n")
file(WRITE "${bad_dir}/corrupt.pcd" "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA zip\n")
file(WRITE "${bad_dir}/nan.pcd" "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA ascii\nnan nan nan\n0 0 0\n")
file(WRITE "${bad_dir}/fake.png" "not a png")
file(WRITE "${bad_dir}/cube.ply"
     "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
     "0 0 1\n0.1 0 1\n0 0.1 1\n0.1 0.1 1\n0 0 1.1\n0.1 0 1.1\n0 0.1 1.1\n0.1 0.1 1.1\n")

veer_add_cli_test(hull_five_people ARGS hull ${cloud} --resolution 0.05 --crop -3,-3,0.5,3,3,4 --min-cluster 20
                  OUTPUT "307200 points in, 239075 valid .*cluster +voxels +after_deletion.*times \\(ms\\): filter")
veer_add_cli_test(hull_five_people_json ARGS hull ${cloud} --resolution 0.05 --inner paper --json
                  OUTPUT "\"clusters\":\\[\\{.*\"invalid_points\":68125")
veer_add_cli_test(hull_ply_pose ARGS hull ${bad_dir}/cube.ply --resolution 0.05 --min-cluster 1
                  --camera-pose 0,0,1,0,0,0,1 --crop -1,-1,1.5,1,1,2.5
                  OUTPUT "8 points in, 8 valid.*0 cropped")
veer_add_cli_test(hull_empty ARGS hull ${bad_dir}/empty.pcd EXIT 2 OUTPUT "veer: error: .*empty.pcd: empty file")
veer_add_cli_test(hull_truncated ARGS hull ${bad_dir}/truncated.pcd EXIT 2 OUTPUT "veer: error: .*truncated")
veer_add_cli_test(hull_corrupt ARGS hull ${bad_dir}/corrupt.pcd EXIT 2 OUTPUT "veer: error: .*DATA 'zip'")
veer_add_cli_test(hull_no_valid_points ARGS hull ${bad_dir}/nan.pcd EXIT 2 OUTPUT "veer: error: .*no valid points")
veer_add_cli_test(hull_fake_png ARGS hull ${bad_dir}/fake.png EXIT 2 OUTPUT "veer: error: .*not a PNG")
veer_add_cli_test(hull_missing ARGS hull ${bad_dir}/missing.pcd EXIT 2 OUTPUT "veer: error: .*cannot open")
veer_add_cli_test(hull_five_people_qhull ARGS hull ${cloud} --resolution 0.05 --hull qhull --min-cluster 20
                  OUTPUT "inner deletion: fast, hull: qhull")
veer_add_cli_test(hull_bad_method ARGS hull ${cloud} --hull magic EXIT 2 OUTPUT "veer: error: --hull: 'magic'")
veer_add_cli_test(hull_bad_inner ARGS hull ${cloud} --inner magic EXIT 2 OUTPUT "veer: error: --inner: 'magic'")
veer_add_cli_test(hull_bad_crop ARGS hull ${cloud} --crop 1,2,3 EXIT 2 OUTPUT "veer: error: --crop: 3 values, need 6")
veer_add_cli_test(hull_bad_pose ARGS hull ${cloud} --camera-pose 0,0,0,0,0,0,2 EXIT 2 OUTPUT "veer: error: --camera-pose")
