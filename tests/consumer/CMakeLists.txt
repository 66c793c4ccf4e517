# A project outside harmonid that uses its installed package, as any other would:
#   cmake -S tests/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<harmonid's prefix>
# scripts/consumer.sh installs the build and builds this against the installation.
cmake_minimum_required(VERSION 3.20)
project(harmonid_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(harmonid 0.1 REQUIRED)
message(STATUS "harmonid ${harmonid_VERSION} from ${harmonid_DIR}, models in ${harmonid_MODELS_DIR}")

add_executable(harmonid_consumer main.cpp)
target_link_libraries(harmonid_consumer PRIVATE harmonid::numeric)
