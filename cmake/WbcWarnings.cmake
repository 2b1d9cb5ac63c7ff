# Strict warnings for project code only: third-party headers come in as SYSTEM
# includes, so their warnings never fail our build.
add_library(wbc_warnings INTERFACE)
add_library(wbc::warnings ALIAS wbc_warnings)
target_compile_options(wbc_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:C,CXX>:-Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror>
  # Clang's -Wconversion also turns on -Wsign-conversion, which GCC keeps
  # separate for C++: the same set of warnings under both compilers.
  $<$<AND:$<COMPILE_LANGUAGE:C,CXX>,$<CXX_COMPILER_ID:Clang>>:-Wno-sign-conversion>)

# Firmware code paths: no exceptions, no RTTI. Host tools may use both (they
# parse files and report errors), so this is opt-in per target.
add_library(wbc_firmware_flags INTERFACE)
add_library(wbc::firmware_flags ALIAS wbc_firmware_flags)
target_compile_options(wbc_firmware_flags INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
