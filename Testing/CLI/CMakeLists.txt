# CLI contract tests: --help, bad input gives a clear message and a non-zero
# exit code, and a small render writes PNG, EXR and timings JSON.
set(cli $<TARGET_FILE:pointgi-render>)
set(tmp "${POINTGI_TEST_TEMP_DIR}")
function (pointgi_cli_test name rc regex)
  add_test(NAME PointGI.CLI.${name}
    COMMAND ${CMAKE_COMMAND}
      "-DCOMMAND=${ARGN}" "-DEXPECT_RC=${rc}" "-DEXPECT_REGEX=${regex}"
      ${POINTGI_CLI_EXTRA}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake")
  set_tests_properties(PointGI.CLI.${name} PROPERTIES LABELS "cli")
endfunction ()

pointgi_cli_test(Help 0 "usage: pointgi render.*--light-intensity" ${cli} --help)
pointgi_cli_test(BadFlag 2 "unknown option '--bogus'" ${cli} --bogus)
pointgi_cli_test(BadNumber 2 "--width needs an integer" ${cli} --width abc)
pointgi_cli_test(OutOfRange 2 "--light-cutoff-angle must be in" ${cli} --light-cutoff-angle 120)
pointgi_cli_test(BadToneMapping 2 "unknown --tone-mapping 'sepia'" ${cli} --tone-mapping sepia)
pointgi_cli_test(UnreadableFile 1 "cannot read '.*no-such-file.vtp': no such file" ${cli} "${tmp}/no-such-file.vtp")
pointgi_cli_test(UnknownExtension 1 "unsupported file type '.xyz'" ${cli} "${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake.xyz")
pointgi_cli_test(EmptyFile 1 "has no points" ${cli} "${POINTGI_TEST_DATA_DIR}/empty.vtk")
pointgi_cli_test(MissingAlbedoArray 1 "--albedo-array 'nope'" ${cli} --scene plane --points 1000 --albedo-array nope)

set(POINTGI_CLI_EXTRA
  "-DEXPECT_FILES=${tmp}/cli_sphere.png\;${tmp}/cli_sphere.exr\;${tmp}/cli_sphere.json"
  "-DJSON=${tmp}/cli_sphere.json"
  "-DJSON_KEYS=median_frame_ms\;frames\;stages_gpu_ms\;bounces_run")
pointgi_cli_test(RenderSphere 0 "median frame"
  ${cli} --scene sphere --points 20000 --width 96 --height 64 --frames 2
  --out "${tmp}/cli_sphere.png" --hdr "${tmp}/cli_sphere.exr" --timings "${tmp}/cli_sphere.json")
set(POINTGI_CLI_EXTRA)

# Presets (vtkPointGIPreset): an unknown name is a usage error naming the choices; each
# preset renders and sets the values documented in Rendering/vtkPointGIPreset.h (read
# back from the pass into the timings JSON); flags after --preset override it.
pointgi_cli_test(PresetBogus 2 "unknown --preset 'bogus' \\(choose fast, balanced, quality, custom\\)"
  ${cli} --preset bogus)
set(_pgi_preset_values
  "fast:bounces_requested=1,vpls=64,interleave=4,ism_resolution=32,pull_push=2,shadow_map_resolution=512"
  "balanced:bounces_requested=2,vpls=256,interleave=4,ism_resolution=32,pull_push=2,shadow_map_resolution=1024"
  "quality:bounces_requested=3,vpls=1024,interleave=4,ism_resolution=64,pull_push=2,shadow_map_resolution=1024")
foreach (entry IN LISTS _pgi_preset_values)
  string(FIND "${entry}" ":" colon)
  string(SUBSTRING "${entry}" 0 ${colon} preset)
  math(EXPR colon "${colon} + 1")
  string(SUBSTRING "${entry}" ${colon} -1 values)
  string(REPLACE "," "\\;" values "${values}")
  set(POINTGI_CLI_EXTRA
    "-DEXPECT_FILES=${tmp}/cli_preset_${preset}.png"
    "-DJSON=${tmp}/cli_preset_${preset}.json"
    "-DJSON_VALUES=preset=${preset}\;${values}")
  pointgi_cli_test(Preset_${preset} 0 "median frame"
    ${cli} --scene plane --points 2000 --width 48 --height 32 --preset ${preset}
    --out "${tmp}/cli_preset_${preset}.png" --timings "${tmp}/cli_preset_${preset}.json")
endforeach ()
set(POINTGI_CLI_EXTRA
  "-DJSON=${tmp}/cli_preset_override.json"
  "-DJSON_VALUES=preset=quality\;vpls=32\;interleave=4\;ism_resolution=64\;bounces_requested=1")
pointgi_cli_test(PresetOverride 0 "median frame"
  ${cli} --scene plane --points 2000 --width 48 --height 32 --preset quality --vpls 32 --bounces 1
  --timings "${tmp}/cli_preset_override.json")
set(POINTGI_CLI_EXTRA
  "-DJSON=${tmp}/cli_glossy.json"
  "-DJSON_VALUES=input=scene:cornell-glossy")
pointgi_cli_test(SceneCornellGlossy 0 "median frame"
  ${cli} --scene cornell-glossy --points 5000 --width 48 --height 32 --bounces 1
  --timings "${tmp}/cli_glossy.json")
set(POINTGI_CLI_EXTRA)
pointgi_cli_test(UnknownScene 2 "unknown --scene 'nope' \\(choose cornell, sphere, plane, cornell-glossy\\)"
  ${cli} --scene nope)

# --orbit / --light-orbit (issue 8): camera-only and light-change sequences for
# timing; each frame after the first turns the camera (light) by DEG degrees.
pointgi_cli_test(OrbitBadValue 2 "option --orbit needs a number, got 'abc'" ${cli} --orbit abc)
pointgi_cli_test(OrbitOutOfRange 2 "option --orbit must be in \\[-360, 360\\], got 400" ${cli} --orbit 400)
pointgi_cli_test(LightOrbitBadValue 2 "option --light-orbit needs a number, got 'nan'" ${cli} --light-orbit nan)
set(POINTGI_CLI_EXTRA
  "-DEXPECT_FILES=${tmp}/cli_orbit.png"
  "-DJSON=${tmp}/cli_orbit.json"
  "-DJSON_KEYS=frame_ms\;stage_runs\;median_frame_ms"
  "-DJSON_VALUES=frames=3\;orbit_deg=30\;light_orbit_deg=5\;stage_runs.camera-gbuffer=3\;stage_runs.light-gbuffer=3\;stage_runs.ism=3")
pointgi_cli_test(Orbit 0 "median frame"
  ${cli} --scene plane --points 2000 --width 48 --height 32 --bounces 1 --frames 3
  --orbit 30 --light-orbit 5 --out "${tmp}/cli_orbit.png" --timings "${tmp}/cli_orbit.json")
set(POINTGI_CLI_EXTRA)

# The camera G-buffer cache (CacheCameraGBuffer): a light change with a still
# camera keeps the camera G-buffer; frames in which nothing changed only
# re-compose; --no-camera-cache redraws it every frame.
set(POINTGI_CLI_EXTRA
  "-DJSON=${tmp}/cli_light_only.json"
  "-DJSON_VALUES=stage_runs.camera-gbuffer=1\;stage_runs.light-gbuffer=3\;stage_runs.direct-lighting=3\;camera_gbuffer_reused=ON\;radiance_reused=OFF")
pointgi_cli_test(CameraCacheLightOnly 0 "median frame"
  ${cli} --scene plane --points 2000 --width 48 --height 32 --bounces 1 --frames 3
  --light-orbit 5 --timings "${tmp}/cli_light_only.json")
set(POINTGI_CLI_EXTRA
  "-DJSON=${tmp}/cli_unchanged.json"
  "-DJSON_VALUES=stage_runs.camera-gbuffer=1\;stage_runs.light-gbuffer=1\;stage_runs.direct-lighting=1\;stage_runs.compose=3\;radiance_reused=ON")
pointgi_cli_test(CameraCacheUnchanged 0 "median frame"
  ${cli} --scene plane --points 2000 --width 48 --height 32 --bounces 1 --frames 3
  --timings "${tmp}/cli_unchanged.json")
set(POINTGI_CLI_EXTRA
  "-DJSON=${tmp}/cli_no_camera_cache.json"
  "-DJSON_VALUES=stage_runs.camera-gbuffer=3\;stage_runs.direct-lighting=3\;camera_gbuffer_reused=OFF\;cache_camera_gbuffer=OFF")
pointgi_cli_test(NoCameraCache 0 "median frame"
  ${cli} --scene plane --points 2000 --width 48 --height 32 --bounces 1 --frames 3
  --light-orbit 5 --no-camera-cache --timings "${tmp}/cli_no_camera_cache.json")
set(POINTGI_CLI_EXTRA)

# The compute-shader ISM path (vtkPointGIISMPass, POINTGI_ISM_SPLATTING=compute
# forces it; the automatic choice takes it only for large clouds) renders two
# bounces (the ISMs run once per bounce) without errors.
set(POINTGI_CLI_EXTRA
  "-DJSON=${tmp}/cli_ism_compute.json"
  "-DJSON_VALUES=bounces_run=2\;stage_runs.ism=4")
pointgi_cli_test(ISMComputeSplatting 0 "median frame"
  ${CMAKE_COMMAND} -E env POINTGI_ISM_SPLATTING=compute
  ${cli} --scene sphere --points 20000 --width 64 --height 48 --bounces 2 --bounce-threshold 0
  --frames 2 --light-orbit 3 --timings "${tmp}/cli_ism_compute.json")
set(POINTGI_CLI_EXTRA)

# The ParaView representation's documented defaults against the pass's.
find_package(Python3 COMPONENTS Interpreter)
if (Python3_Interpreter_FOUND)
  add_test(NAME PointGI.CLI.DefaultsMatchParaView
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_defaults.py" ${cli}
      "${PROJECT_SOURCE_DIR}/Plugin/Representation/PointGI.xml" "${tmp}/cli_defaults.json")
  set_tests_properties(PointGI.CLI.DefaultsMatchParaView PROPERTIES LABELS "cli"
    FAIL_REGULAR_EXPRESSION "FAILED")
endif ()
