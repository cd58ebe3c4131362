# Every dependency comes from a Debian 12 package; scripts/install-deps installs them.
find_package(PkgConfig REQUIRED)

# Bullet in double precision: float64 keeps the stiff PD loop and contact solve accurate over
# 15 s episodes, and costs ~5 % in the benchmark. pkg-config carries -DBT_USE_DOUBLE_PRECISION;
# find_package(Bullet) would silently give the float32 build.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)
