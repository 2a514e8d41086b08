icp_max_iterations: 10
? [a, b]
: 1
