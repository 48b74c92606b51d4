#pragma once
//! Fast decimal formatting of doubles for the result files, character for character the same as
//! printf's "%.<P>g" and "%.<D>f" (C locale).
//!
//! The fast path scales |v| by an exactly representable power of ten (one correctly rounded
//! multiplication or division, so the scaled value is within half an ulp of the exact one) and
//! rounds it to an integer; when the scaled value lies so close to a rounding boundary (a
//! half-way point) that this error could change the rounding, and for values outside the fast
//! path's range (very large or small, non-finite), it falls back to std::to_chars, which rounds
//! the exact binary value. So the result is always the exactly rounded one
//! (tests/unit/test_number_format.cpp compares both forms).
#include <cstddef>
#include <string>

namespace fdyn {

//! Bytes format_general / format_fixed may write from buf on: the longest text (with the fixed
//! magnitude limit below) and the pieces copied in fixed 16-byte blocks. Bytes past the returned
//! end may have been written (scratch), always within these.
inline constexpr std::size_t kNumberBufferSize = 48;

//! Writes v as printf("%.<precision>g") would (precision 1..15) into buf (at least
//! kNumberBufferSize chars); returns one past the last character (no terminating NUL).
char* format_general(char* buf, double v, int precision);

//! Writes v as printf("%.<decimals>f") would (decimals 0..15) into buf (at least
//! kNumberBufferSize chars); returns one past the last character. (A value too long for the buffer,
//! |v| >= 1e21 or so, is written in the shortest exact form instead.)
char* format_fixed(char* buf, double v, int decimals);

//! Appends format_general(v, precision) to out.
void append_general(std::string& out, double v, int precision);
//! Appends format_fixed(v, decimals) to out.
void append_fixed(std::string& out, double v, int decimals);

}  // namespace fdyn
