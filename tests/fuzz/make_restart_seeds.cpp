// Writes the small synthetic archives of the restart seed corpus (tests/fuzz/corpus/restart/):
// valid "slurry-restart" v1 archives with every dataset kind, empty datasets, and the wrong format
// name / version. Built by hand when the corpus is regenerated (see tests/fuzz/README.md):
//   g++ -std=c++20 -Isolver tests/fuzz/make_restart_seeds.cpp solver/io/h5archive.cpp \
//       -I/usr/include/hdf5/serial -lhdf5_serial -o /tmp/make_restart_seeds && /tmp/make_restart_seeds DIR
#include <cstdint>
#include <string>
#include <vector>

#include <hdf5.h>

#include "io/h5archive.hpp"

using slurry::io::H5Writer;

int main(int argc, char** argv) {
  if (argc != 2) return 1;
  const std::string d = argv[1];
  {
    H5Writer w(d + "/synthetic_every_kind.h5", "slurry-restart", 1);
    w.put_i64("step", {300});
    w.put("populations", std::vector<double>{1.0 / 3, 1.0 / 18, -0.0, 1e-300});
    w.put_u64("seed", {1, 0xffffffffffffffffULL});
    w.put_string("spec", std::string("suspension: {d_over_nx: 0.125}\n\0tail", 36));
    w.put_i64("series_position", {61, 4096});
    w.put("cost", std::vector<double>{0.5, 0.25});
    w.commit();
  }
  {
    H5Writer w(d + "/synthetic_empty_datasets.h5", "slurry-restart", 1);
    w.put_i64("step", {});
    w.put("populations", std::vector<double>{});
    w.put_string("spec", "");
    w.commit();
  }
  {
    H5Writer w(d + "/synthetic_no_datasets.h5", "slurry-restart", 1);
    w.commit();
  }
  {
    H5Writer w(d + "/synthetic_wrong_format.h5", "slurry-snapshot", 1);
    w.put_i64("step", {1});
    w.commit();
  }
  {
    H5Writer w(d + "/synthetic_wrong_version.h5", "slurry-restart", 2);
    w.put_i64("step", {1});
    w.commit();
  }
  {
    // a plain HDF5 file with the library's default (version 0) superblock and v1 object headers,
    // which carry no metadata checksums: the kind of file the archive writer never produces
    hid_t f = H5Fcreate((d + "/plain_hdf5_v0_superblock.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    hsize_t n = 4;
    hid_t s = H5Screate_simple(1, &n, nullptr);
    hid_t ds = H5Dcreate2(f, "step", H5T_STD_I64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const long long v[4] = {1, 2, 3, 4};
    H5Dwrite(ds, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    H5Dclose(ds), H5Sclose(s), H5Fclose(f);
  }
  return 0;
}
