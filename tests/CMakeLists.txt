# Cross-cutting tests: the test harnesses themselves, and (as they land)
# integration tests over several parts. Unit tests live beside their units.
add_subdirectory(harness)
