#pragma once
// Typed per-point fields, shared by the PCD and PLY readers.
#include <unpile/sensing/cloud_io.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace unpile::cloud {

[[noreturn]] void bad(const std::string& what);

struct Field {
  std::string name;
  char type = 'F';  // F (float), U (unsigned), I (signed)
  int size = 4;     // bytes
  int count = 1;    // values per point
};

// Throws unless `type`/`size` is one of F4 F8 U1 U2 U4 U8 I1 I2 I4 I8.
void checkType(const Field& f, const std::string& where);
double binaryValue(const char* p, const Field& f, bool swap_bytes);
// A decimal (or nan, inf) of field `f`: float fields are parsed as float, so
// that the shortest decimal of a float gives that float back.
double textValue(std::string_view token, const Field& f);

// Where x, y, z and label are among `fields`: x y z must be there as floats
// with one value each; label, if there, an integer.
struct Columns {
  int x = -1, y = -1, z = -1, label = -1;
};
Columns findColumns(const std::vector<Field>& fields, const std::string& where);
// The point from the first value of each field.
LabelledPoint makePoint(const std::vector<double>& values, const Columns& c);

Cloud decodePcd(std::string_view bytes);
Cloud decodePly(std::string_view bytes);

}  // namespace unpile::cloud
