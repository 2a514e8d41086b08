icp_algorithm: lm
icp_max_iterations: 10
min_points: 50
min_correspondences: 45
map_frame: map
