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
# --lights in any combination: the spot, the sun, the sky and a point light (its six views).
pointgi_cli_test(LightsAll 0 "median frame .* 8 light view\\(s\\) and the sky"
  ${cli} --scene street --points 3000 --width 32 --height 24 --sky-samples 8
  --lights spot,sun,sky,point --point-light-position 0,0.5,1.5 --up 0,1,0)
pointgi_cli_test(LightsSunNoSky 0 "median frame .* 1 light view\\(s\\)\n"
  ${cli} --scene street --points 3000 --width 32 --height 24 --lights sun --up 0,1,0)
pointgi_cli_test(LightsUnknown 2 "--lights: unknown light 'moon' \\(choose spot, sun, sky, point\\)"
  ${cli} --lights sun,moon)
pointgi_cli_test(PointLightNeedsPosition 2 "--lights point needs a --point-light-position"
  ${cli} --lights point)
pointgi_cli_test(PointLightStepNeedsPosition 2 "--point-light-step moves the last --point-light-position; none was given"
  ${cli} --point-light-step 0.1,0,0)
pointgi_cli_test(UnknownScene 2 "unknown --scene 'nope' \\(choose cornell, sphere, plane, cornell-glossy, street\\)"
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

# The sun's position for a date and place (libnova) against pvlib's NREL SPA, and the
# place from a LAS file's CRS (PROJ), in
# the venv's Python (Tools/setup.d/70-solar.sh installs pvlib); skipped, naming
# what is missing, without it.
set(_solar_python "${PROJECT_SOURCE_DIR}/.venv/bin/python")
if (EXISTS "${_solar_python}")
  add_test(NAME PointGI.CLI.SolarPosition
    COMMAND "${_solar_python}" "${PROJECT_SOURCE_DIR}/Testing/Python/check_solar_position.py" ${cli}
      "${tmp}/solar_position" "${PROJECT_SOURCE_DIR}/Testing/Data/LiDAR/autzen_trim.laz")
  set_tests_properties(PointGI.CLI.SolarPosition PROPERTIES LABELS "cli"
    FAIL_REGULAR_EXPRESSION "FAILED" SKIP_RETURN_CODE 77)
else ()
  add_test(NAME PointGI.CLI.SolarPosition
    COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: missing dependency: the project's venv Python with pvlib (./pointgi setup)")
  set_tests_properties(PointGI.CLI.SolarPosition PROPERTIES LABELS "cli" DISABLED TRUE)
endif ()

# The settings table (Rendering/vtkPointGISettings.h) against the ServerManager
# XML (defaults, ranges, choices; every GI property accounted for) and the CLI
# (--help, defaults reported, every flag reaching the pass): check_settings.py.
find_package(Python3 COMPONENTS Interpreter)
if (Python3_Interpreter_FOUND)
  add_test(NAME PointGI.CLI.SettingsTable
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_settings.py" ${cli}
      "${PROJECT_SOURCE_DIR}/Plugin/Representation/PointGI.xml" "${tmp}/settings_table")
  set_tests_properties(PointGI.CLI.SettingsTable PROPERTIES LABELS "cli"
    FAIL_REGULAR_EXPRESSION "FAILED")
else ()
  # Registered all the same: ctest reports it skipped, naming what is missing.
  add_test(NAME PointGI.CLI.SettingsTable
    COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: missing dependency: a Python 3 interpreter (find_package(Python3))")
  set_tests_properties(PointGI.CLI.SettingsTable PROPERTIES LABELS "cli"
    SKIP_REGULAR_EXPRESSION "SKIPPED: missing dependency")
endif ()

# pointgi-prepare on its own (issue 15). PointGIPrepareTest deletes the output,
# runs pointgi-prepare and checks what it wrote (TestPointGIPrepare.cxx): a
# Normals array of unit vectors, a radius array of positive finite values about
# a point spacing, an albedo array when --albedo-from is given. The LAZ case
# needs the venv Python with laspy + lazrs: without it the test is SKIPPED
# (exit code 77) and says which dependency is missing.
add_executable(PointGIPrepareTest TestPointGIPrepare.cxx)
target_link_libraries(PointGIPrepareTest PRIVATE
  PointGI::Rendering VTK::CommonCore VTK::CommonDataModel VTK::IOLegacy)
set(prepare $<TARGET_FILE:pointgi-prepare>)
set(_prep_tile "${POINTGI_TEST_DATA_DIR}/LiDAR/autzen_trim.laz")
set(_prep_sdata "${POINTGI_TEST_TEMP_DIR}/stress") # written by PointGI.Stress.CLI.WriteDataFiles
function (pointgi_prepare_test name python output points)
  add_test(NAME PointGI.CLI.Prepare.${name}
    COMMAND PointGIPrepareTest ${prepare} "${python}" "${output}" ${points} ${ARGN})
  set_tests_properties(PointGI.CLI.Prepare.${name} PROPERTIES LABELS "cli" TIMEOUT 180
    SKIP_RETURN_CODE 77)
endfunction ()
# The LiDAR tile (110000 points, RGB): normals towards +Z (measured smallest
# n_z 5e-5), albedo from RGB (measured range [0.021, 0.839]), median radius /
# nearest-neighbour distance 1.95 (band [1, 3]).
pointgi_prepare_test(LAZ "${POINTGI_LIDAR_PYTHON}" "${tmp}/prepare_autzen.vtk" 110000
  --albedo --up --radius-band 1 3 -- "${_prep_tile}" --estimate-normals --albedo-from rgb)
# A Cornell box without normals (vtkPointGISceneSource asked for 5000 points, seed
# 1, gives 4964): the estimated normals against the generator's, measured 0.867
# of the points within |cos| >= 0.9 (the rest at the room's edges and the
# boxes' corners; bound 0.8).
pointgi_prepare_test(NoNormals - "${tmp}/prepare_nonormals.vtk" 4964
  --cornell 5000 1 --minfrac 0.8 --radius-band 1 3 -- "${_prep_sdata}/nonormals.vtk" --estimate-normals --orientation none)
# --radius-scale took effect: twice the default 1.3 doubles the radius over the
# nearest-neighbour distance (measured median 2.05 at 1.3: band [1, 3] for the
# default cases, [3, 6] here).
pointgi_prepare_test(RadiusScale - "${tmp}/prepare_radius_scale.vtk" 4964
  --radius-band 3 6 -- "${_prep_sdata}/nonormals.vtk" --estimate-normals --radius-scale 2.6)
set_tests_properties(PointGI.CLI.Prepare.NoNormals PointGI.CLI.Prepare.RadiusScale PROPERTIES
  FIXTURES_REQUIRED stress_data)
# COPC input, coarse levels only (--copc-max-level): laspy's simple.copc.laz has
# 24 / 66 / 197 / 778 points in levels 0-3, so levels 0-1 are 90 points (the
# reader's level order: TestLiDARCOPC). The file comes from laspy's sdist
# (./pointgi setup unpacks it); without it the test says so and is skipped.
set(_prep_copc "${PROJECT_SOURCE_DIR}/.deps/laspy-testdata/simple.copc.laz")
if (EXISTS "${_prep_copc}")
  pointgi_prepare_test(COPCMaxLevel "${POINTGI_LIDAR_PYTHON}" "${tmp}/prepare_copc.vtk" 90
    --radius-band 0.5 4 -- "${_prep_copc}" --estimate-normals --copc-max-level 1)
else ()
  add_test(NAME PointGI.CLI.Prepare.COPCMaxLevel COMMAND ${CMAKE_COMMAND} -E echo
    "SKIPPED: laspy's COPC test file ${_prep_copc} is missing (./pointgi setup unpacks it)")
  set_tests_properties(PointGI.CLI.Prepare.COPCMaxLevel PROPERTIES LABELS "cli"
    SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif ()
# Bad input: one clear message, a non-zero exit code, no output written.
function (pointgi_prepare_bad name rc regex)
  add_test(NAME PointGI.CLI.Prepare.${name}
    COMMAND ${CMAKE_COMMAND}
      "-DCOMMAND=${ARGN}" "-DEXPECT_RC=${rc}" "-DEXPECT_REGEX=${regex}"
      "-DEXPECT_NO_FILES=${tmp}/prepare_bad.vtk"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake")
  set_tests_properties(PointGI.CLI.Prepare.${name} PROPERTIES LABELS "cli")
endfunction ()
pointgi_prepare_bad(Help 0 "usage: pointgi-prepare INPUT --output.*--albedo-from" ${prepare} --help)
pointgi_prepare_bad(MissingFile 1 "pointgi-prepare: cannot read '.*no-such-file.laz': no such file"
  ${prepare} "${tmp}/no-such-file.laz" --output "${tmp}/prepare_bad.vtk")
pointgi_prepare_bad(BadFlag 2 "pointgi-prepare: unknown option '--bogus' \\(see --help\\)"
  ${prepare} "${_prep_tile}" --bogus --output "${tmp}/prepare_bad.vtk")
pointgi_prepare_bad(NoOutput 2 "pointgi-prepare: no --output given" ${prepare} "${_prep_tile}")
pointgi_prepare_bad(BadAlbedoFrom 2 "unknown --albedo-from 'paint' \\(rgb, intensity, classification\\)"
  ${prepare} "${_prep_tile}" --albedo-from paint --output "${tmp}/prepare_bad.vtk")
pointgi_prepare_bad(BadRadiusScale 2 "--radius-scale needs a positive number"
  ${prepare} "${_prep_tile}" --radius-scale -1 --output "${tmp}/prepare_bad.vtk")
pointgi_prepare_bad(UnsupportedType 1 "unsupported file type '.xyz'"
  ${prepare} "${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake.xyz" --output "${tmp}/prepare_bad.vtk")
pointgi_prepare_bad(AlbedoWithoutRGB 1 "--albedo-from rgb: '.*nonormals.vtk' has no point array 'RGB'"
  ${prepare} "${_prep_sdata}/nonormals.vtk" --albedo-from rgb --output "${tmp}/prepare_bad.vtk")
set_tests_properties(PointGI.CLI.Prepare.AlbedoWithoutRGB PROPERTIES FIXTURES_REQUIRED stress_data)
pointgi_prepare_bad(BadCOPCMaxLevel 2 "--copc-max-level needs a level in \\[0, 64\\]"
  ${prepare} "${_prep_tile}" --copc-max-level -1 --output "${tmp}/prepare_bad.vtk")
pointgi_prepare_bad(COPCMaxLevelNotCOPC 1 "--copc-max-level: '.*autzen_trim.laz' is not a COPC file"
  ${prepare} "${_prep_tile}" --copc-max-level 1 --output "${tmp}/prepare_bad.vtk")
pointgi_prepare_bad(COPCMaxLevelNotLAZ 1 "--copc-max-level applies to COPC .laz input only"
  ${prepare} "${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake" --copc-max-level 1 --output "${tmp}/prepare_bad.vtk")
# The LAS decoder's Python missing: one clear message naming it (needs no venv).
pointgi_prepare_bad(NoPython 1 "LAS/LAZ input needs the project's Python with laspy, '/nonexistent/python' is missing"
  ${CMAKE_COMMAND} -E env POINTGI_PYTHON=/nonexistent/python
  ${prepare} "${_prep_tile}" --output "${tmp}/prepare_bad.vtk")

# Flags in any order (through the user's command, ./pointgi render), and valid
# timings JSON for any output path.
add_test(NAME PointGI.CLI.FlagOrder
  COMMAND ${CMAKE_COMMAND} "-DPOINTGI=${PROJECT_SOURCE_DIR}/pointgi" "-DBUILD=${CMAKE_BINARY_DIR}"
    "-DOUT=${tmp}/flag_order" "-DTOOL=$<TARGET_FILE:pointgi-image-compare>"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/check_cli_permutations.cmake")
set_tests_properties(PointGI.CLI.FlagOrder PROPERTIES LABELS "cli" TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "FAILED:")
