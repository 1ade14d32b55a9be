// .mat writing through libmatio: one MAT_C_DOUBLE column vector per name.
#include "bioaware/io/mat_file.hpp"

#include <matio.h>

#include "bioaware/core/error.hpp"

namespace bioaware::io {

void writeMat(const std::string& path, const std::vector<std::string>& names,
              const std::vector<std::vector<double>>& columns) {
  if (names.size() != columns.size())
    throw InputError("columns", showValue(names.size()) + " names for " + showValue(columns.size()) + " columns");
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  if (!mat) throw InputError(path, "cannot create the .mat file");
  bool ok = true;
  for (std::size_t i = 0; i < names.size() && ok; ++i) {
    size_t dims[2] = {columns[i].size(), 1};
    // matio does not write through the pointer (MAT_F_DONT_COPY_DATA off: it copies).
    matvar_t* v = Mat_VarCreate(names[i].c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                const_cast<double*>(columns[i].data()), 0);
    ok = v && Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE) == 0;
    if (v) Mat_VarFree(v);
  }
  Mat_Close(mat);
  if (!ok) throw InputError(path, "cannot write a variable of the .mat file");
}

}  // namespace bioaware::io
