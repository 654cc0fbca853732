// Reads a point cloud and prints its size and its noise about the surface (geometry/surface_noise.h).
//   cloud_noise CLOUD
#include <cstdio>
#include <exception>

#include "geometry/surface_noise.h"
#include "io/point_cloud_io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: cloud_noise CLOUD\n");
    return 2;
  }
  try {
    const dfnf::PointCloud cloud = dfnf::read_point_cloud(argv[1]);
    std::printf("points %zu noise %.6f\n", cloud.points.size(), dfnf::estimate_surface_noise(cloud.points));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cloud_noise: %s\n", e.what());
    return 1;
  }
  return 0;
}
