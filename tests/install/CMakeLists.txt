# The installed package as a user meets it: installed into a temporary prefix, examples/ built
# against it and run. And the example as built in the tree.
add_test(NAME install_and_embed
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(install_and_embed PROPERTIES TIMEOUT 600)
if(TARGET embed_controller)
  add_test(NAME embed_controller_in_tree COMMAND embed_controller)
endif()
