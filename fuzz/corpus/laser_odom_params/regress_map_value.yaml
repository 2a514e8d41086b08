icp_algorithm: {lm: 1}
