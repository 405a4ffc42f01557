# The project's warning set, applied to every target of ours through dexplan_warnings().
add_library(dexplan_warnings INTERFACE)
target_compile_options(dexplan_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
    -Wnull-dereference -Wimplicit-fallthrough -Wformat=2
    # GCC 12 reports std::string concatenation at -O3 as overlapping memcpy (GCC bug 105329).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
    $<$<BOOL:${DEXPLAN_WERROR}>:-Werror>)

# Third-party headers are included as system headers so that their warnings are not ours.
function(dexplan_target target)
    target_link_libraries(${target} PRIVATE dexplan_warnings)
endfunction()
