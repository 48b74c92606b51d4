#pragma once
//! The command line's memory set-up, once at the start of the process (before any work).
//!
//! A run fills a few megabytes of fresh memory (the parsed input files, the model tables, the time
//! history, the result files' text). With the C library's defaults every 4 KB page of it is a page
//! fault when first written, and large blocks are mapped and unmapped one by one, so memory freed
//! after loading is not reused. Page faults are expensive on virtual machines (about 8 us each on
//! the development machine: a few thousand per run). With glibc on Linux this:
//!  - serves every allocation from the heap and never returns heap memory to the system while the
//!    process runs (memory freed after loading serves the history and the result files);
//!  - grows the heap in large steps and marks it for transparent huge pages (2 MB pages, where the
//!    system allows them: /sys/kernel/mm/transparent_hugepage/enabled "madvise" or "always"), one
//!    fault per 2 MB; the allocations that follow start on the second huge page of the grown range
//!    (the first was written to while growing it, and stays in small pages).
//! Elsewhere (other C libraries, sanitizer allocators, huge pages disabled) it changes nothing.
//! Results do not depend on it (docs/benchmarks.md gives the effect on run times).
namespace fdyn::cli {

void set_up_heap();

}  // namespace fdyn::cli
