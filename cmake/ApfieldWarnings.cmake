# Warning flags for apfield's own targets (never forced on projects that use the library).
add_library(apfield_warnings INTERFACE)
add_library(apfield::warnings ALIAS apfield_warnings)
target_compile_options(apfield_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wold-style-cast
  -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough -Wcast-qual -Wundef
  # Designated initialisers that leave out members with default initialisers are how apfield's
  # definition structs are meant to be used; GCC 12 warns about them all the same.
  -Wno-missing-field-initializers
  $<$<BOOL:${APFIELD_WARNINGS_AS_ERRORS}>:-Werror>
  # GCC 12 reports -Wrestrict inside libstdc++ for ordinary std::string concatenation at -O2
  # (GCC bug 105329, fixed in GCC 13): a false positive in the library, not in our code.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)

# Floating-point contraction (fused multiply-add) changes results between machines and
# compilers; keeping it off makes trajectories bit-identical wherever apfield is built.
add_library(apfield_determinism INTERFACE)
add_library(apfield::determinism ALIAS apfield_determinism)
target_compile_options(apfield_determinism INTERFACE -ffp-contract=off)
