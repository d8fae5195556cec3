// FURROW_LOOP_HOT marks the exhaustive Hamming loops of the geometric check. On x86-64 builds
// without -mpopcnt it compiles them twice (POPCNT and the portable default) and picks one at load
// time, as vocab/src/hot.hpp does for the vocabulary.
#pragma once

#if defined(__x86_64__) && !defined(__POPCNT__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(FURROW_LOOP_NO_CLONES)
#define FURROW_LOOP_HOT __attribute__((target_clones("popcnt", "default")))
#else
#define FURROW_LOOP_HOT
#endif
