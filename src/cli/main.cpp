// cli: the `starling` command. Parses arguments and configs, validates them at the boundary,
// and wires the layers together. It owns no simulation, storage or learning logic itself.
#include <iostream>

int main() {
  std::cout << "starling\n";
  return 0;
}
