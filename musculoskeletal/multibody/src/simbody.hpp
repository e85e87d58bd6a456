#pragma once
// Include Simbody through this header only (never from a public header).
//
// Debian's Simbody 3.7 is built without NDEBUG, and the layout of its State internals
// (CacheEntryInfo's version fields) depends on NDEBUG: including its headers with -DNDEBUG (our
// Release builds) gives inline code that corrupts the library's states (crashes in realizeTopology,
// "q versions didn't match"). So its headers are parsed with NDEBUG undefined, and NDEBUG (and
// assert) are restored afterwards for the rest of the including file.
#ifdef NDEBUG
#define CAPKIT_SIMBODY_RESTORE_NDEBUG
#undef NDEBUG
#endif
#include <Simbody.h>
#ifdef CAPKIT_SIMBODY_RESTORE_NDEBUG
#undef CAPKIT_SIMBODY_RESTORE_NDEBUG
#define NDEBUG
#include <cassert>  // re-reads NDEBUG: assert() is a no-op again below
#endif
