// affmap: the command line of the affordance-mapping pipeline.
#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  std::printf("affmap %s\n", AFFMAP_VERSION);
  return 0;
}
