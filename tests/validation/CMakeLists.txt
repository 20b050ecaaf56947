# Validation tests: each runs `sphase validate NAME`, which prints measured/reference/error/tolerance
# lines and exits non-zero on any failure.
set(SPHASE_VALIDATIONS_CI "" CACHE INTERNAL "")
function(sphase_add_validation name)
  add_test(NAME validate_${name}
           COMMAND sphase validate ${name} --output ${CMAKE_BINARY_DIR}/validation/${name})
  set_tests_properties(validate_${name} PROPERTIES LABELS validation)
endfunction()
