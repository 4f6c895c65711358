// Writes the HDF5 seeds of fuzz/corpus/fuzz_packing_reader (run by fuzz/make_corpus.sh):
// a tiny packing in the engine's layout (docs/interfaces.md §2) and a few near misses.
// Usage: make_seed_h5 OUTDIR
#include <string>

#include "../tests/analysis/h5_writer.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string dir = argv[1];
  testh5::Spec s;
  s.lx = s.ly = 4e-5;  // 4 d, d = 10 µm
  for (int i = 0; i < 4; ++i) {
    s.position.push_back(packstat::Vec3(1e-5 * i, 5e-6 + 1e-5 * i, 5e-6 + 2e-6 * i));
    s.radius.push_back(5e-6);
    s.weight.push_back(1.2e-11);
    s.vdw_net.push_back(1e-9 * i);
    s.vdw_sum.push_back(2e-9);
    s.contact_net.push_back(i == 0 ? 0.0 : 1e-10);
    s.contact_sum.push_back(3e-10);
  }
  testh5::write(dir + "/tiny.h5", s);
  testh5::Spec t = s;
  t.omit = {"/particles/weight", "/particles/vdw_force_net", "/particles/vdw_force_sum",
            "/particles/contact_force_net", "/particles/contact_force_sum"};
  testh5::write(dir + "/tiny_noforces.h5", t);
  t = s;
  t.format = "other-program";
  testh5::write(dir + "/tiny_otherformat.h5", t);
  t = s;
  t.position_columns = 2;
  testh5::write(dir + "/tiny_position_2cols.h5", t);
  t = s;
  t.radius.pop_back();
  testh5::write(dir + "/tiny_short_radius.h5", t);
  return 0;
}
