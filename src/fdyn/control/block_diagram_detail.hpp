#pragma once
//! Loader functions of the block-diagram controller (block_diagram.cpp, block_diagram_tables.cpp);
//! not part of the public interface.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "fdyn/control/block_diagram.hpp"

namespace fdyn::detail {

//! " (did you mean 'x'?)" for the closest of `names`, or "".
std::string closest(const std::string& s, const std::vector<std::string>& names);

//! A lookup block's signal unit: the dimension of its table axis and SI per signal unit.
struct TableUnit {
  Dim dim = Dim::none;
  double factor = 1.0;
};
//! The table node of a lookup block: `table:` inline, or `table_from: {file, path}` (a table in
//! another YAML file, e.g. a controller's generated trim tables; path: keys joined by '.').
//! `units: [x, (y,) value]` are the signals' units: the table may then give its numbers in any
//! unit of the same dimension ("0 deg", "220 km/h"); without, its numbers are plain.
//! `files` holds the files read so far by one load (each file is parsed once for all its tables).
std::pair<ConfigNode, std::vector<TableUnit>> lookup_table_node(const ConfigNode& bn, std::size_t n,
                                                                std::map<std::string, ConfigNode>& files);

//! The `op:` of a function block (did-you-mean on an unknown name).
BlockDiagram::Op read_function_op(const ConfigNode& op);

}  // namespace fdyn::detail
