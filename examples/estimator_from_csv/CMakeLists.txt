# A project outside footfall's build that uses the installed footfall package:
#   cmake -S examples/estimator_from_csv -B build-example -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-example
#   build-example/estimator_from_csv <prefix>/share/footfall/urdf/cheetah3.urdf REC.fmi2.csv REC.outputs.csv
cmake_minimum_required(VERSION 3.22)
project(estimator_from_csv LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# The estimator needs Eigen only; the dynamics terms it consumes come from footfall::model
# (URDF -> rigid-body terms), which brings Simbody, SUNDIALS and urdfdom along.
find_package(footfall 0.1 REQUIRED COMPONENTS estimator model)

add_executable(estimator_from_csv main.cpp)
target_link_libraries(estimator_from_csv PRIVATE footfall::estimator footfall::model)
