#pragma once
//! Tables (math/table.hpp) read from vehicle and controller files: inline breakpoints, pairs or a
//! CSV file beside the YAML file, with units.
#include "fdyn/io/config.hpp"
#include "fdyn/math/table.hpp"

namespace fdyn {

//! Reads a 1-D table from a file node. Accepted forms:
//!   {x: [...], y: [...]}                          (x in unit x_dim, y in y_dim)
//!   [[x0, y0], [x1, y1], ...]                     (pairs)
//!   {csv: file.csv, x_column: 0, y_column: 1}     (CSV with a header row; columns by index or name)
//! Errors name the file, field and the offending breakpoint.
Table1D read_table1d(const ConfigNode& n, Dim x_dim, Dim y_dim);
//! Reads a 2-D table: {x: [...], y: [...], values: [[row for x0], [row for x1], ...]}.
Table2D read_table2d(const ConfigNode& n, Dim x_dim, Dim y_dim, Dim v_dim);

}  // namespace fdyn
