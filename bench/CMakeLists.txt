find_package(benchmark REQUIRED)

# Penetration queries: our SAT next to Bullet's GJK/EPA on the same pairs (docs/benchmarks.md).
add_executable(sat_bench sat_bench.cpp)
target_link_libraries(sat_bench PRIVATE unpile::geometry PkgConfig::BULLET benchmark::benchmark_main)

# Pose refinement study: thesis Table 4.1 / Figs. 4.6-4.7 on stacked piles (docs/benchmarks.md).
add_executable(refine_bench refine_bench.cpp)
target_link_libraries(refine_bench PRIVATE unpile::refine unpile::io benchmark::benchmark)
