find_package(benchmark REQUIRED)

# Penetration queries: our SAT next to Bullet's GJK/EPA on the same pairs (docs/benchmarks.md).
add_executable(sat_bench sat_bench.cpp)
target_link_libraries(sat_bench PRIVATE unpile::geometry PkgConfig::BULLET benchmark::benchmark_main)

# Pose refinement study: thesis Table 4.1 / Figs. 4.6-4.7 on stacked or settled piles (docs/benchmarks.md).
add_executable(refine_bench refine_bench.cpp)
target_link_libraries(refine_bench PRIVATE unpile::refine unpile::simulation unpile::statics unpile::io benchmark::benchmark)

# Support analysis study: thesis Table 5.4 / Fig. 5.12 on stacked and physics-settled piles of every kind,
# with the oracle in the same run (docs/benchmarks.md).
add_executable(analysis_bench analysis_bench.cpp settled_piles.cpp)
target_link_libraries(analysis_bench PRIVATE unpile::decision unpile::io unpile::simulation benchmark::benchmark)

# Simulation: generating and settling piles; oracle time per removal next to analyze's (docs/benchmarks.md).
add_executable(simulation_bench simulation_bench.cpp)
target_link_libraries(simulation_bench PRIVATE unpile::simulation benchmark::benchmark_main)

# Pair features and support probabilities of a 5-object set from a 300k-point cloud (docs/benchmarks.md).
add_executable(learning_bench learning_bench.cpp)
target_link_libraries(learning_bench PRIVATE unpile::learning benchmark::benchmark_main)

# Possible worlds and the expected-cost decision: exact for N = 3..8, sampled at 10 and 20 (docs/benchmarks.md).
add_executable(worlds_bench worlds_bench.cpp)
target_link_libraries(worlds_bench PRIVATE unpile::worlds benchmark::benchmark_main)
