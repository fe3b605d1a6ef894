// The README's library example, built against the installed package.
#include <fuzzymorph/fuzzymorph.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <iostream>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  auto e = fuzzymorph::read_wkt_polygon_file<K>(argv[1]);
  auto f = fuzzymorph::read_wkt_polygon_file<K>(argv[2]);
  fuzzymorph::Polygon_morpher_2<K> morph(e, f);
  for (auto [i, j] : morph.correspondence().pairs) std::cout << i << " -> " << j << '\n';
  std::cout << fuzzymorph::write_wkt_polygon(morph.polygon_at(0.5)) << '\n';
  std::cout << "sim_p = " << morph.correspondence().similarity << '\n';
}
