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

std::vector<double> readMatColumn(const std::string& path, const std::string& name) {
  mat_t* mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  if (!mat) throw InputError(path, "cannot open the .mat file");
  matvar_t* v = Mat_VarRead(mat, name.c_str());
  std::vector<double> out;
  const bool ok = v && v->class_type == MAT_C_DOUBLE && v->rank == 2 && (v->dims[1] == 1 || v->dims[0] == 0) && !v->isComplex;
  if (ok && v->data) {
    const double* d = static_cast<const double*>(v->data);
    out.assign(d, d + v->dims[0]);
  }
  if (v) Mat_VarFree(v);
  Mat_Close(mat);
  if (!ok) throw InputError(path + ": " + name, "missing or not a double column vector");
  return out;
}

void concatenateMat(const std::vector<std::string>& parts, const std::string& path,
                    const std::vector<std::string>& names) {
  std::vector<std::vector<double>> one(1);
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  if (!mat) throw InputError(path, "cannot create the .mat file");
  bool ok = true;
  for (std::size_t i = 0; i < names.size() && ok; ++i) {
    std::vector<double>& column = one[0];
    column.clear();
    for (const std::string& part : parts) {
      const std::vector<double> piece = readMatColumn(part, names[i]);
      column.insert(column.end(), piece.begin(), piece.end());
    }
    size_t dims[2] = {column.size(), 1};
    matvar_t* v = Mat_VarCreate(names[i].c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, column.data(), 0);
    ok = v && Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE) == 0;
    if (v) Mat_VarFree(v);
  }
  Mat_Close(mat);
  if (!ok) throw InputError(path, "cannot write a variable of the .mat file");
}

}  // namespace bioaware::io
