# The evaluation pipeline's Python tests (scripts/xilight_eval), run with pytest inside the
# project's virtual environment (scripts/python-env.sh creates it: the first test below, as a
# fixture, so that parallel tests never race to create it). Label "python".
set(XILIGHT_RUN_PYTEST ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.sh)

add_test(NAME python_env COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/python-env.sh)
set_tests_properties(python_env PROPERTIES LABELS python FIXTURES_SETUP python_env TIMEOUT 600)

foreach(name metrics compare gltf references direct_agreement sweep_scenes indirect dark_room clean_tree
             reduced_sweep results_doc)
  add_test(NAME python_${name}
           COMMAND bash ${XILIGHT_RUN_PYTEST} $<TARGET_FILE:xilight> ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python_${name} PROPERTIES LABELS python FIXTURES_REQUIRED python_env TIMEOUT 300)
endforeach()

# The test models of scenes/models/ are generated: regenerated in memory, they must match the
# committed files byte for byte and pass the generator's checks (scripts/make_test_models.py).
add_test(NAME test_models_are_up_to_date
         COMMAND bash -c "python=$(bash \"$1/scripts/python-env.sh\") && exec \"$python\" \"$1/scripts/make_test_models.py\" --check"
                 test_models_are_up_to_date ${PROJECT_SOURCE_DIR})
set_tests_properties(test_models_are_up_to_date PROPERTIES LABELS python FIXTURES_REQUIRED python_env TIMEOUT 300)
