# Golden-image tests: each scene in scenes/ with each technique, rendered on
# the Vulkan device and compared with tests/golden/*.png by `xilight diff`,
# with the default tolerance of xilight_add_golden_test (docs/ci.md: what
# lavapipe's code for other CPUs differs by, scripts/golden-variance.sh
# measures it; golden_tolerance shows that it still catches regressions).
include(${PROJECT_SOURCE_DIR}/cmake/XilightGoldenTest.cmake)
set(golden_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(driver_file ${golden_dir}/DRIVER)

xilight_add_golden_driver_check(DRIVER_FILE ${driver_file})
# The thesis's three techniques, with its constant ambient term; each with
# the default 4x multisampling and without (the *_msaa1 goldens).
foreach(msaa 4 1)
  if(msaa EQUAL 4)
    set(suffix "")
  else()
    set(suffix "_msaa${msaa}")
  endif()
  foreach(technique phong hard seed)
    xilight_add_golden_test(NAME cornell_box_${technique}${suffix}
                            SCENE ${PROJECT_SOURCE_DIR}/scenes/cornell_box.gltf
                            GOLDEN ${golden_dir}/cornell_box_${technique}${suffix}.png
                            DRIVER_FILE ${driver_file}
                            ARGS --technique ${technique} --indirect constant --size 256x256 --shadow-map 1024
                                 --msaa ${msaa})
  endforeach()
  # The default: indirect light from the probes.
  xilight_add_golden_test(NAME cornell_box_default${suffix}
                          SCENE ${PROJECT_SOURCE_DIR}/scenes/cornell_box.gltf
                          GOLDEN ${golden_dir}/cornell_box_default${suffix}.png
                          DRIVER_FILE ${driver_file}
                          ARGS --size 256x256 --shadow-map 1024 --msaa ${msaa})
endforeach()

# soft, the shadows as the area light casts them, with the constant ambient.
xilight_add_golden_test(NAME cornell_box_soft
                        SCENE ${PROJECT_SOURCE_DIR}/scenes/cornell_box.gltf
                        GOLDEN ${golden_dir}/cornell_box_soft.png
                        DRIVER_FILE ${driver_file}
                        ARGS --technique soft --indirect constant --size 256x256 --shadow-map 1024)

# Four lights of four kinds at once, each shadowed by its own maps (direct
# light only: the constant ambient of a sun over an open floor saturates).
xilight_add_golden_test(NAME several_lights_hard
                        SCENE ${PROJECT_SOURCE_DIR}/scenes/hard/several_lights.gltf
                        GOLDEN ${golden_dir}/several_lights_hard.png
                        DRIVER_FILE ${driver_file}
                        ARGS --technique hard --indirect none --size 256x256 --shadow-map 1024)

# glTF models as a viewer shows them (scenes/models/): textures, the
# metallic-roughness BRDF, the default sun and sky, the default tone curve.
foreach(model textured_box mr_spheres textured_pbr)
  xilight_add_golden_test(NAME model_${model}
                          SCENE ${PROJECT_SOURCE_DIR}/scenes/models/${model}.gltf
                          GOLDEN ${golden_dir}/model_${model}.png
                          DRIVER_FILE ${driver_file}
                          ARGS --size 192x192 --shadow-map 1024)
endforeach()

# Khronos samples from Debian's assimp-testmodels (scripts/install-deps.sh installs it): a GLB's
# embedded textures, KHR_texture_transform's test card seen straight on (a flat model), the clear
# coat's test card, a specular-glossiness box (converted), the Draco-compressed engine framed whole
# (its own camera's 18 degrees crop it), Cameras.gltf through its orthographic camera, and the
# morph-target cube and the skinned strip posed by their animations at 1 s.
# Each entry: name|file|the arguments it adds.
set(khronos_samples /usr/share/assimp/models/glTF2)
foreach(sample "box_textured_glb|BoxTextured-glTF-Binary/BoxTextured.glb|"
               "texture_transform|textureTransform/TextureTransformTest.gltf|"
               "clear_coat|ClearCoat-glTF/ClearCoatTest.gltf|"
               "spec_gloss_box|BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf|"
               "draco_engine|draco/2CylinderEngine.gltf|--fit"
               "cameras_orthographic|cameras/Cameras.gltf|--camera 1"
               "morph_cube_at_1s|glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf|--time 1"
               "simple_skin_at_1s|simple_skin/simple_skin.gltf|--time 1")
  string(REPLACE "|" ";" fields "${sample}")
  list(GET fields 0 name)
  list(GET fields 1 file)
  list(GET fields 2 added)
  separate_arguments(added UNIX_COMMAND "${added}")
  xilight_add_golden_test(NAME khronos_${name}
                          SCENE ${khronos_samples}/${file}
                          GOLDEN ${golden_dir}/khronos_${name}.png
                          DRIVER_FILE ${driver_file}
                          ARGS --size 192x192 --shadow-map 1024 ${added})
endforeach()

# Goldens stay small: the folder must not grow past 2 MiB.
add_test(NAME golden_budget
         COMMAND bash -c "size=$(du -sb '${golden_dir}' | cut -f1); echo \"goldens: $size bytes of 2097152\"; [ $size -le 2097152 ]")
set_tests_properties(golden_budget PROPERTIES LABELS golden)

# A golden test made to fail writes its artifacts and report, and blessing mends it.
add_test(NAME golden_selftest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_golden_selftest.sh $<TARGET_FILE:xilight>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/cmake/xilight-golden-test.sh)
set_tests_properties(golden_selftest PROPERTIES LABELS golden SKIP_RETURN_CODE 77)

# The default tolerance fails on a shadow moved by one texel, a flipped
# texture and a colour 2/255 off over 1% of the image.
string(JOIN " " golden_tolerance ${XILIGHT_GOLDEN_TOLERANCE})
add_test(NAME golden_tolerance
         COMMAND bash -c "python=$(bash \"$1/scripts/python-env.sh\") && export GALLIUM_OVERRIDE_CPU_CAPS=\${GALLIUM_OVERRIDE_CPU_CAPS-$2} && shift 2 && exec \"$python\" \"$@\""
                 golden_tolerance ${PROJECT_SOURCE_DIR} ${XILIGHT_GOLDEN_CPU_CAPS} ${CMAKE_CURRENT_SOURCE_DIR}/test_tolerance.py
                 $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/golden-tolerance "${golden_tolerance}")
set_tests_properties(golden_tolerance PROPERTIES LABELS "golden;python" FIXTURES_REQUIRED python_env TIMEOUT 300)

add_test(NAME golden_determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_determinism.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(golden_determinism PROPERTIES LABELS golden SKIP_RETURN_CODE 77)
