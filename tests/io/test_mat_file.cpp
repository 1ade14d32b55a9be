// The .mat writer against matio's own reader: every column back by name, bit for bit, and
// errors that name the path.
#include <gtest/gtest.h>
#include <matio.h>

#include <cmath>
#include <filesystem>

#include "bioaware/io/mat_file.hpp"
#include "test_util.hpp"

namespace bioaware::io {
namespace {

std::vector<double> readColumn(const std::string& path, const std::string& name) {
  mat_t* mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  EXPECT_NE(mat, nullptr) << path;
  if (!mat) return {};
  matvar_t* v = Mat_VarRead(mat, name.c_str());
  std::vector<double> out;
  if (v && v->class_type == MAT_C_DOUBLE && v->rank == 2 && v->dims[1] == 1) {
    const double* d = static_cast<const double*>(v->data);
    out.assign(d, d + v->dims[0]);
  }
  if (v) Mat_VarFree(v);
  Mat_Close(mat);
  return out;
}

TEST(MatFile, ColumnsReadBackByName) {
  const std::string path = (std::filesystem::temp_directory_path() / "bioaware_mat_test.mat").string();
  const std::vector<double> t = {0.0, 1e-3, 2e-3}, f = {0.1, std::nan(""), -2.5e-7};
  writeMat(path, {"t_s", "force_N", "empty"}, {t, f, {}});
  EXPECT_EQ(readColumn(path, "t_s"), t);
  const auto g = readColumn(path, "force_N");
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0], f[0]);
  EXPECT_TRUE(std::isnan(g[1]));
  EXPECT_EQ(g[2], f[2]);
  std::filesystem::remove(path);
}

TEST(MatFile, ErrorsNameThePath) {
  test::expectInputError([] { writeMat("/no/such/dir/x.mat", {"a"}, {{1.0}}); }, "/no/such/dir/x.mat", "cannot create");
  test::expectInputError([] { writeMat("/tmp/x.mat", {"a", "b"}, {{1.0}}); }, "columns", "2 names for 1 columns");
}

}  // namespace
}  // namespace bioaware::io
