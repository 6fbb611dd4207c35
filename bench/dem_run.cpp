// `dem_run SCENE OUT_DIR [THREADS [CHECKPOINT]]`: the same run as `ccnbd dem run SCENE --out
// OUT_DIR --threads THREADS [--resume CHECKPOINT]` (dem::run_scene), linked against dem/ alone, so
// that DEM studies (scripts/dem-quasistatic.sh with DEM_RUN=...) do not wait for the FEM build.
#include "ccnbd/core/log.hpp"
#include "ccnbd/dem/run.hpp"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
  if (argc < 3 || argc > 5)
  {
    std::cerr << "usage: dem_run SCENE OUT_DIR [THREADS [CHECKPOINT]]\n";
    return 2;
  }
  try
  {
    ccnbd::dem::RunOptions o;
    o.out_dir      = argv[2];
    o.threads      = argc >= 4 ? std::atoi(argv[3]) : 1;
    if (argc == 5)
      o.resume = argv[4];
    o.command_line = std::string("dem_run ") + argv[1] + " " + argv[2];
    ccnbd::dem::run_scene(argv[1], o);
  }
  catch (const std::exception& e)
  {
    std::cerr << "dem_run: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
