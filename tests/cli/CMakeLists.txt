# The CLI contract (exit codes, one-line errors with FILE:LINE, no partial
# output, JSON fields), tested by running the real binary.
set(FIX ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(MG $<TARGET_FILE:motiongen>)
set(CLIP ${MOTIONGEN_DATA_DIR}/cmu/35/35_01.amc)

add_test(NAME cli.fixtures COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_fixtures.sh ${MOTIONGEN_DATA_DIR} ${FIX})
set_tests_properties(cli.fixtures PROPERTIES FIXTURES_SETUP cli_fixtures LABELS "cli")

function(cli_test name)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED cli_fixtures LABELS "cli")
endfunction()

cli_test(version 0 "^motiongen [0-9]+\\.[0-9]+\\.[0-9]+$" - -- ${MG} --version)
cli_test(info_version 0 "^motiongen [0-9]" - -- ${MG} info --version)
cli_test(convert_version 0 "^motiongen [0-9]" - -- ${MG} convert --version)
cli_test(help 0 "info" - -- ${MG} --help)
cli_test(info_help 0 "Usage: motiongen info" - -- ${MG} info --help)
cli_test(convert_help 0 "Usage: motiongen convert" - -- ${MG} convert --help)
cli_test(no_command 2 - "^motiongen: error: " -- ${MG})
cli_test(unknown_command 2 - "^motiongen: error: unknown command 'frobnicate'" -- ${MG} frobnicate)
cli_test(unknown_option 2 - "^motiongen: error: .*--colour" -- ${MG} info ${CLIP} --colour)
cli_test(info_missing_file 2 - "^motiongen: error: [^ ]*nothing\\.amc: cannot open" -- ${MG} info ${FIX}/nothing.amc)
cli_test(info_no_skeleton 2 - "^motiongen: error: .*nothing_01\\.amc: no skeleton.*--asf" -- sh -c "cp ${CLIP} /tmp/nothing_01.amc && ${MG} info /tmp/nothing_01.amc")
cli_test(info_text 0 "frames: +358" EMPTY -- ${MG} info ${CLIP})
cli_test(info_json 0 "^\\{.*\\}$" EMPTY --json-has frames=358 --json-has bones=31 --json-has channels=62 --json-has fps=120.0
         -- ${MG} info ${CLIP} --json)
cli_test(info_json_asf_from_manifest 0 - - --json-has frames=148 --json-has bones=31
         -- ${MG} info ${MOTIONGEN_DATA_DIR}/cmu/09/09_01.amc --json)
cli_test(info_bad_number 2 - "^motiongen: error: [^ ]*35_90\\.amc:10: bone 'upperneck' value 1: 'abc' is not a number"
         -- ${MG} info ${FIX}/35_90.amc)
cli_test(info_truncated 2 - "^motiongen: error: [^ ]*35_91\\.amc:64: frame 3 is incomplete" -- ${MG} info ${FIX}/35_91.amc)
cli_test(info_frame_order 2 - "^motiongen: error: [^ ]*35_92\\.amc:34: frame number 5 out of order" -- ${MG} info ${FIX}/35_92.amc)
cli_test(info_garbage 2 - "^motiongen: error: [^ ]*garbage\\.amc:1: binary data" -- ${MG} info ${FIX}/garbage.amc --asf ${FIX}/35.asf)
cli_test(info_bad_bvh 2 - "^motiongen: error: [^ ]*bad\\.bvh:15: frame 2 has 2 values.*the hierarchy has 3 channels" -- ${MG} info ${FIX}/bad.bvh)
cli_test(convert_bad_input_writes_nothing 2 - "^motiongen: error: [^ ]*35_91\\.amc:64:" --absent ${FIX}/out_bad.bvh
         -- ${MG} convert ${FIX}/35_91.amc ${FIX}/out_bad.bvh)
cli_test(convert_bad_input_keeps_saved_file 2 - "^motiongen: error: " --keeps ${FIX}/saved.bvh "keep me"
         -- ${MG} convert ${FIX}/35_90.amc ${FIX}/saved.bvh)
cli_test(convert_bad_output_type 2 - "^motiongen: error: [^ ]*out\\.txt: output must end in \\.amc, \\.bvh, \\.glb or \\.gltf" --absent ${FIX}/out.txt
         -- ${MG} convert ${CLIP} ${FIX}/out.txt)
cli_test(convert_unwritable 2 - "^motiongen: error: /nonexistent-dir/x\\.bvh: cannot write" -- ${MG} convert ${CLIP} /nonexistent-dir/x.bvh)
cli_test(convert_amc_to_bvh 0 "^wrote [^ ]*35_01\\.bvh \\(358 frames at 120 fps\\)$" EMPTY -- ${MG} convert ${CLIP} ${FIX}/35_01.bvh)
cli_test(convert_resample 0 "90 frames at 30 fps" EMPTY -- ${MG} convert ${CLIP} ${FIX}/35_01_30.amc --fps 30 --asf ${FIX}/35.asf)
cli_test(convert_bad_fps 2 - "^motiongen: error: .*--fps" -- ${MG} convert ${CLIP} ${FIX}/x.bvh --fps -3)
cli_test(convert_amc_to_glb 0 "^wrote [^ ]*35_01\\.glb \\(358 frames at 120 fps, 31 joints\\)$" EMPTY
         -- ${MG} convert ${CLIP} ${FIX}/35_01.glb)
cli_test(convert_bad_input_writes_no_glb 2 - "^motiongen: error: [^ ]*35_91\\.amc:64:" --absent ${FIX}/out_bad.glb
         -- ${MG} convert ${FIX}/35_91.amc ${FIX}/out_bad.glb)
# Arrays and pictures.
cli_test(export_positions 0 "^wrote [^ ]*p\\.npy \\(positions, 358 x 31 x 3 float32\\)$" EMPTY
         -- ${MG} export ${CLIP} -o ${FIX}/p.npy)
cli_test(export_rotations_json 0 - EMPTY --json-has what=\"rotations\" --json-has rotation=\"6d\" --json-has dtype=\"float64\"
         -- ${MG} export ${CLIP} --what rotations --rotation 6d --dtype float64 -o ${FIX}/r.csv --json)
cli_test(export_bad_output_type 2 - "^motiongen: error: [^ ]*p\\.txt: output must end in \\.npy or \\.csv" --absent ${FIX}/p.txt
         -- ${MG} export ${CLIP} -o ${FIX}/p.txt)
cli_test(export_bad_input_writes_nothing 2 - "^motiongen: error: [^ ]*35_91\\.amc:64:" --absent ${FIX}/bad.npy
         -- ${MG} export ${FIX}/35_91.amc -o ${FIX}/bad.npy)
cli_test(render_png 0 "^wrote [^ ]*strip\\.png \\(2 clips, 8 frames each\\)$" EMPTY
         -- ${MG} render ${CLIP} ${MOTIONGEN_DATA_DIR}/cmu/09/09_01.amc -o ${FIX}/strip.png --cell 64)
cli_test(render_gif 0 "^wrote [^ ]*walk\\.gif \\(1 clip, 4 frames each\\)$" EMPTY
         -- ${MG} render ${CLIP} -o ${FIX}/walk.gif --frames 1:40:10 --cell 64 --view side)
cli_test(render_frames_outside 2 - "^motiongen: error: .*not all in the clip's 358" --absent ${FIX}/far.png
         -- ${MG} render ${CLIP} -o ${FIX}/far.png --frames 300:400)
cli_test(render_bad_frames 2 - "^motiongen: error: --frames takes A:B:STEP" --absent ${FIX}/x.png
         -- ${MG} render ${CLIP} -o ${FIX}/x.png --frames a:b)
# BVH -> AMC writes the ASF beside it, and the pair loads again.
cli_test(convert_bvh_to_amc_pair 0 - - --json-has frames=358 --json-has bones=31
         -- sh -c "${MG} convert ${CLIP} ${FIX}/pair.bvh >/dev/null && ${MG} convert ${FIX}/pair.bvh ${FIX}/pair.amc >/dev/null && ${MG} info ${FIX}/pair.amc --json")

# Discriminator: train on HDM05 (actor mm held out), recognise, corrupt model.
set(HDM ${MOTIONGEN_DATA_DIR}/hdm05/cut_amc)
add_test(NAME cli.discriminator_train
         COMMAND ${EXPECT} 0 "^wrote .*hdm\\.disc$" EMPTY --
                 ${MG} discriminator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --styles squat,hop,rotate
                 --exclude-subjects mm -o ${FIX}/hdm.disc --threads 2 --auto off)
set_tests_properties(cli.discriminator_train PROPERTIES FIXTURES_REQUIRED cli_fixtures FIXTURES_SETUP cli_model LABELS "cli")
function(cli_model_test name)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_model" LABELS "cli")
endfunction()
cli_model_test(recognize_json 0 "^.\"accepted.:(true|false),.*nearest_style.:.squat.*votes.*windows" EMPTY
               -- ${MG} recognize ${FIX}/hdm.disc ${HDM}/squat1Reps/HDM_mm_squat1Reps_037_120.amc --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --json)
cli_model_test(discriminator_show 0 "crucial joints" EMPTY -- ${MG} discriminator show ${FIX}/hdm.disc)
# --crucial-by out-of-fold: show prints the held-out accuracy that ranked the DOF.
cli_model_test(discriminator_show_out_of_fold 0 "^crucial joints: .*[(]accuracy on held-out windows[)]$" EMPTY
               -- sh -c "${MG} discriminator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --styles squat,hop --exclude-subjects mm --crucial-by out-of-fold -o ${FIX}/oof.disc --threads 2 >/dev/null && ${MG} discriminator show ${FIX}/oof.disc")
# --root-motion: the model keeps the setting and its two channels.
cli_model_test(discriminator_root_motion 0 "root_motion[.]speed.:.*.root_motion.:true" EMPTY
               -- sh -c "${MG} discriminator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --styles squat,hop --exclude-subjects mm --root-motion -o ${FIX}/rm.disc --threads 2 >/dev/null && ${MG} discriminator show ${FIX}/rm.disc --json")
cli_model_test(recognize_corrupt_model 2 - "^motiongen: error: [^ ]*corrupt\\.disc: discriminator model checksum mismatch"
               -- sh -c "cp ${FIX}/hdm.disc ${FIX}/corrupt.disc && printf 'XXXX' | dd of=${FIX}/corrupt.disc bs=1 seek=200 conv=notrunc status=none && ${MG} recognize ${FIX}/corrupt.disc ${CLIP}")
cli_model_test(recognize_not_a_model 2 - "^motiongen: error: [^ ]*35_01\\.amc: not a motiongen discriminator model" -- ${MG} recognize ${CLIP} ${CLIP})
cli_test(discriminator_needs_subcommand 2 - "^motiongen: error: " -- ${MG} discriminator)
cli_model_test(discriminator_show_short_clips 0 "clips shorter than a window: (crops of 96 frames|whole clips) [(]auto: [0-9]+/[0-9]+ out-of-fold clips named right" EMPTY
               -- ${MG} discriminator show ${FIX}/hdm.disc)
cli_test(discriminator_bad_short_crop 2 - "^motiongen: error: --short-crop must be auto, 0 or a frame count of at least 2 [(]got '1'[)]$"
         -- ${MG} discriminator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --styles squat,hop --short-crop 1 -o ${FIX}/x.disc)
cli_test(eval_bad_short_crop 2 - "^motiongen: error: --short-crop must be auto, 0 or a frame count of at least 2 [(]got 'often'[)]$"
         -- ${MG} eval discriminator --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --dataset cmu --short-crop often --out ${FIX}/x-eval)
cli_test(train_one_style 2 - "^motiongen: error: --styles needs at least two styles"
         -- ${MG} discriminator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --styles squat -o ${FIX}/x.disc)
# --auto (the default): a recognizer chosen by inner cross-validation (the
# quick grid here), its candidate table, show, recognize, and its errors.
add_test(NAME cli.discriminator_train_auto
         COMMAND ${EXPECT} 0 "^trained in [0-9]+ s. wrote .*hdm\\.recog$" "^candidate 1/4 voter .* % named right" --
                 ${MG} discriminator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --styles squat,hop,rotate
                 --exclude-subjects mm -o ${FIX}/hdm.recog --threads 2 --auto quick)
set_tests_properties(cli.discriminator_train_auto PROPERTIES FIXTURES_REQUIRED cli_fixtures FIXTURES_SETUP cli_recognizer LABELS "cli")
function(cli_recognizer_test name)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_recognizer" LABELS "cli")
endfunction()
cli_recognizer_test(recognize_auto_json 0 "\"accepted\":(true|false),.*\"method\":\"[a-z_]+ .*\"nearest_style\":\"squat\".*\"scores\":[{]\"hop\":" EMPTY
               -- ${MG} recognize ${FIX}/hdm.recog ${HDM}/squat1Reps/HDM_mm_squat1Reps_037_120.amc --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --json)
cli_recognizer_test(discriminator_show_auto 0 "^[{]\"candidates\":..*\"chosen\":[0-3],.*\"folds_rule\":\"by (subject|trial).*\"kind\":\"recognizer\",\"limits\":[{]\"hop\":" EMPTY
               -- ${MG} discriminator show ${FIX}/hdm.recog --json)
cli_recognizer_test(discriminator_show_auto_table 0 "^ [*]  (paper|voter|minirocket|knn_dtw|ensemble) " EMPTY -- ${MG} discriminator show ${FIX}/hdm.recog)
cli_recognizer_test(recognize_auto_rule 2 - "^motiongen: error: [^ ]*hdm\\.recog: --rule applies to discriminator models"
               -- ${MG} recognize ${FIX}/hdm.recog ${HDM}/squat1Reps/HDM_mm_squat1Reps_037_120.amc --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --rule paper)
cli_recognizer_test(recognize_auto_corrupt 2 - "^motiongen: error: [^ ]*corrupt\\.recog: recognizer model checksum mismatch"
               -- sh -c "cp ${FIX}/hdm.recog ${FIX}/corrupt.recog && printf 'XXXX' | dd of=${FIX}/corrupt.recog bs=1 seek=200 conv=notrunc status=none && ${MG} recognize ${FIX}/corrupt.recog ${CLIP}")
# A BVH of the same clip, mapped onto the ASF by joint name, is recognised too.
cli_model_test(recognize_bvh 0 "nearest_style.:.squat" EMPTY
               -- sh -c "${MG} convert ${HDM}/squat1Reps/HDM_mm_squat1Reps_037_120.amc ${FIX}/squat.bvh --asf ${MOTIONGEN_DATA_DIR}/hdm05/asf/HDM_mm.asf >/dev/null && ${MG} recognize ${FIX}/hdm.disc ${FIX}/squat.bvh --asf ${MOTIONGEN_DATA_DIR}/hdm05/asf/HDM_mm.asf --json")
# A BVH written from an AMC has the ASF's own bone names (the asf map): no --asf needed.
cli_model_test(recognize_bvh_without_asf 0 "squat\\.bvh: squat " EMPTY
               -- sh -c "${MG} convert ${HDM}/squat1Reps/HDM_mm_squat1Reps_037_120.amc ${FIX}/squat.bvh --asf ${MOTIONGEN_DATA_DIR}/hdm05/asf/HDM_mm.asf >/dev/null && ${MG} recognize ${FIX}/hdm.disc ${FIX}/squat.bvh")

# Generator: a tiny model (one epoch), then a continuation that loads again.
add_test(NAME cli.generator_train
         COMMAND ${EXPECT} 0 "^wrote .*walk\\.gen \\(checkpoint of the last epoch: .*walk\\.gen\\.ckpt\\)$" EMPTY --
                 ${MG} generator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk --subjects 35
                 -o ${FIX}/walk.gen --hidden 8 --layers 1 --epochs 1 --threads 1)
set_tests_properties(cli.generator_train PROPERTIES FIXTURES_REQUIRED cli_fixtures FIXTURES_SETUP cli_gen LABELS "cli")
# The DCT predictor as a style generator: trained, then a continuation that loads again.
cli_test(generator_train_dct_generate 0 - EMPTY --json-has frames=598 --json-has bones=31
         -- sh -c "${MG} generator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk --subjects 35 -o ${FIX}/walk_dct.gen --arch dct --layers 1 --epochs 1 --threads 1 >/dev/null && ${MG} generate ${FIX}/walk_dct.gen --seed-clip ${CLIP} --seed-frames 358 --frames 240 -o ${FIX}/cont_dct.amc >/dev/null && ${MG} info ${FIX}/cont_dct.amc --json")
function(cli_gen_test name)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_gen" LABELS "cli")
endfunction()
cli_gen_test(generate_amc_pair_loads 0 - EMPTY --json-has frames=598 --json-has bones=31
             -- sh -c "${MG} generate ${FIX}/walk.gen --seed-clip ${CLIP} --seed-frames 358 --frames 240 -o ${FIX}/cont.amc >/dev/null && ${MG} info ${FIX}/cont.amc --json")
cli_gen_test(generate_bvh 0 "^wrote [^ ]*cont\\.bvh \\(200 seed frames \\+ 100 generated, walk, 120 fps\\)$" EMPTY
             -- ${MG} generate ${FIX}/walk.gen --seed-clip ${CLIP} --seed-frames 200 --frames 100 -o ${FIX}/cont.bvh)
cli_gen_test(generate_bad_model 2 - "^motiongen: error: [^ ]*35_01\\.amc: not a motiongen generator model"
             -- ${MG} generate ${CLIP} --seed-clip ${CLIP} --frames 10 -o ${FIX}/never.amc)
cli_gen_test(generate_too_many_seed_frames 2 - "^motiongen: error: .*--seed-frames 999 exceeds" --absent ${FIX}/never2.amc
             -- ${MG} generate ${FIX}/walk.gen --seed-clip ${CLIP} --seed-frames 999 --frames 10 -o ${FIX}/never2.amc)
cli_gen_test(eval_generator_json 0 "^.\"clips_used.:\\[[0-9]+,[0-9]+\\].*nearest_neighbour.*zero_velocity" EMPTY
             -- ${MG} eval generator ${FIX}/walk.gen --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk
                --trials 35_01,35_02 --seed-frames 120 --horizons 30,60 --json)
# The nearest-neighbour baseline searches the training side only: the style's
# clips not among --trials, or the --database-trials given.
cli_gen_test(eval_generator_nn_database 0 "nearest_neighbour_database.:\\[.02_01.,.02_02.,.35_03.,.35_04.,.35_05.,.35_06.,.35_07.,.35_08.,.35_09.,.35_10.,.35_11.\\]" EMPTY
             -- ${MG} eval generator ${FIX}/walk.gen --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk
                --trials 35_01,35_02 --seed-frames 120 --horizons 30 --json)
cli_gen_test(eval_generator_nn_database_given 0 "nearest_neighbour_database.:\\[.35_04.,.35_05.\\]" EMPTY
             -- ${MG} eval generator ${FIX}/walk.gen --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk
                --trials 35_01 --database-trials 35_04,35_05 --seed-frames 120 --horizons 30 --json)
cli_gen_test(eval_generator_bad_horizon 2 - "^motiongen: error: --horizons takes positive frame counts, not '-5'"
             -- ${MG} eval generator ${FIX}/walk.gen --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk --horizons 10,-5)
cli_gen_test(eval_generator_horizon_suffix 2 - "^motiongen: error: --horizons takes numbers, not '10x'"
             -- ${MG} eval generator ${FIX}/walk.gen --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk --horizons 10x)
# --rollout 0 is the automatic rollout (the residual preset's default), and the help says so.
cli_test(generator_train_rollout_auto_help 0 "rollout INT:NONNEGATIVE +model steps of the rollout loss [(]dct: the predicted horizon[)]. 0 [(]default[)]: auto" EMPTY
         -- ${MG} generator train --help)
# --max-memory: the clips streamed from their files; a cap that holds them all gives the model of the plain run.
cli_test(generator_train_streamed_is_held 0 "streamed under --max-memory 4 GB, 1 training chunks" EMPTY
         -- sh -c "${MG} generator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk --subjects 35 -o ${FIX}/held.gen --hidden 8 --layers 1 --epochs 2 --threads 1 >/dev/null && ${MG} generator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk --subjects 35 -o ${FIX}/streamed.gen --hidden 8 --layers 1 --epochs 2 --threads 1 --max-memory 4 && cmp ${FIX}/held.gen ${FIX}/streamed.gen")
cli_test(generator_train_streamed_small_cap 0 "streamed under --max-memory 0.001 GB, ([2-9]|[1-9][0-9]+) training chunks" EMPTY
         -- ${MG} generator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk --subjects 35 -o ${FIX}/small_cap.gen --hidden 8 --layers 1 --epochs 2 --threads 1 --max-memory 0.001)
cli_test(launch_not_training 2 - "^motiongen: error: launch runs `generator train ...` or `eval benchmark cmu-mocap ...`"
         -- ${MG} launch --nproc 2 -- info ${CLIP})
cli_test(launch_sets_rank 2 - "^motiongen: error: launch sets --rank itself" --absent ${FIX}/never_launch.gen
         -- ${MG} launch --nproc 2 -- generator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk --rank 1 -o ${FIX}/never_launch.gen)
cli_test(generator_train_bad_rendezvous 2 - "^motiongen: error: rendezvous must be tcp://HOST:PORT or file://PATH" --absent ${FIX}/never_rdv.gen
         -- ${MG} generator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk --subjects 35 --world-size 2 --rendezvous udp://x:1 -o ${FIX}/never_rdv.gen --epochs 1)
cli_test(generator_train_bad_tempo 2 - "^motiongen: error: training tempo must be in \\[0.25, 4\\]" --absent ${FIX}/never5.gen
         -- ${MG} generator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --style walk --subjects 35 --tempo 1,9 -o ${FIX}/never5.gen --epochs 1)
cli_gen_test(generate_bank_sequence 0 "^wrote [^ ]*seq\\.amc \\(200 seed frames \\+ 150 generated, walk 100 -> walk 50, 120 fps\\)" EMPTY
             -- sh -c "rm -rf ${FIX}/bank && mkdir -p ${FIX}/bank && cp ${FIX}/walk.gen ${FIX}/bank/ && ${MG} generate --bank ${FIX}/bank --styles walk:100,walk:50 --seed-clip ${CLIP} --seed-frames 200 -o ${FIX}/seq.amc")
cli_gen_test(generate_bank_missing_style 2 - "^motiongen: error: [^ ]*bank2: no model of style 'run' in the bank"
             -- sh -c "rm -rf ${FIX}/bank2 && mkdir -p ${FIX}/bank2 && cp ${FIX}/walk.gen ${FIX}/bank2/ && ${MG} generate --bank ${FIX}/bank2 --styles run:10 --seed-clip ${CLIP} -o ${FIX}/never3.amc")
cli_gen_test(repair 0 "^wrote [^ ]*repaired\\.amc \\(2 bones repaired over frames 150-200, model\\)" EMPTY
             -- ${MG} repair ${FIX}/walk.gen ${CLIP} --missing lfemur,ltibia --frames 150-200 -o ${FIX}/repaired.amc)
cli_gen_test(repair_bad_frames 2 - "^motiongen: error: --frames takes A-B" -- ${MG} repair ${FIX}/walk.gen ${CLIP} --missing lfemur --frames 20 -o ${FIX}/never4.amc)

# Getting the data, through the CLI, from a local server (no internet).
# reproduce on the tiny config: report, figures, same numbers as the eval commands, reuse on re-run.
add_test(NAME cli.reproduce_tiny COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_cli.sh ${MG} ${MOTIONGEN_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/reproduce_work)
math(EXPR long_timeout "600 * ${MOTIONGEN_TIMEOUT_SCALE}")
set_tests_properties(cli.reproduce_tiny PROPERTIES LABELS "cli" TIMEOUT ${long_timeout})
# SIGKILL at random moments: no partial output at a final name, resume and reuse after it; one run per folder.
foreach(crash generator distributed reproduce reproduce_lock)
  add_test(NAME cli.crash_${crash} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/crash_${crash}.sh ${MG} ${MOTIONGEN_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/crash_${crash}_work)
  math(EXPR crash_timeout "180 * ${MOTIONGEN_TIMEOUT_SCALE}")
  set_tests_properties(cli.crash_${crash} PROPERTIES LABELS "cli" TIMEOUT ${crash_timeout})
endforeach()
cli_test(data_index 0 "^wrote [^ ]*index\\.tsv \\(1 ASF, 11 AMC, 0 BVH. 0 skipped\\)$" EMPTY
         -- ${MG} data index ${PROJECT_SOURCE_DIR}/tests/fixtures/clips -o ${FIX}/index.tsv)
cli_test(data_index_not_a_folder 2 - "^motiongen: error: [^ ]*nowhere: not a folder$" --absent ${FIX}/none.tsv
         -- ${MG} data index ${FIX}/nowhere -o ${FIX}/none.tsv)
add_test(NAME cli.data_fetch_cmu COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fetch_cli.sh ${MG} ${MOTIONGEN_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fetch_work)
set_tests_properties(cli.data_fetch_cmu PROPERTIES LABELS "cli" TIMEOUT 60)
add_test(NAME cli.data_fetch_cmu_default
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fetch_default_cli.sh ${MG} ${MOTIONGEN_DATA_DIR}
                 ${PROJECT_SOURCE_DIR}/data/cmu-default.tsv ${CMAKE_CURRENT_BINARY_DIR}/fetch_default_work)
set_tests_properties(cli.data_fetch_cmu_default PROPERTIES LABELS "cli" TIMEOUT 120)

# The browser viewer in headless Chromium (label "browser").
find_program(CHROMIUM_EXECUTABLE chromium)
if(CHROMIUM_EXECUTABLE)
  add_test(NAME cli.view_browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_browser.sh ${MG} ${MOTIONGEN_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/view_work)
  set_tests_properties(cli.view_browser PROPERTIES LABELS "browser" TIMEOUT 180)
  add_test(NAME cli.view_gltf_browser
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_gltf_browser.sh ${MG} ${MOTIONGEN_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/view_gltf_work)
  set_tests_properties(cli.view_gltf_browser PROPERTIES LABELS "browser" TIMEOUT 180)
else()
  message(WARNING "chromium not found: the viewer test is not registered (run scripts/setup.sh)")
endif()

# The pipeline: recognise, then continue in the recognised (or forced) style.
add_test(NAME cli.run_forced_style
         COMMAND ${EXPECT} 0 "\"forced_style\":\"walk\".*\"frames_generated\":120.*\"frames_written\":478.*\"output\":\"[^\"]*run1\\.amc\"" EMPTY
                 -- sh -c "rm -rf ${FIX}/runbank && mkdir -p ${FIX}/runbank && cp ${FIX}/walk.gen ${FIX}/runbank/ && ${MG} run ${CLIP} --discriminator ${FIX}/hdm.disc --bank ${FIX}/runbank --frames 120 --style walk -o ${FIX}/run1.amc --json && test -s ${FIX}/run1.json && ${MG} info ${FIX}/run1.amc | grep -q 'frames: *478'")
set_tests_properties(cli.run_forced_style PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_model;cli_gen" LABELS "cli")
# grab is not one of the model's styles (squat, hop, rotate).
add_test(NAME cli.run_not_in_database
         COMMAND ${EXPECT} 0 "\"accepted\":false.*\"frames_generated\":0.*\"output\":null.*\"style\":null" EMPTY --absent ${FIX}/run2.amc
                 -- sh -c "rm -rf ${FIX}/runbank2 && mkdir -p ${FIX}/runbank2 && cp ${FIX}/walk.gen ${FIX}/runbank2/ && ${MG} run ${HDM}/grabHighR/HDM_mm_grabHighR_017_120.amc --asf ${MOTIONGEN_DATA_DIR}/hdm05/asf/HDM_mm.asf --discriminator ${FIX}/hdm.disc --bank ${FIX}/runbank2 --frames 120 -o ${FIX}/run2.amc --json")
set_tests_properties(cli.run_not_in_database PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_model;cli_gen" LABELS "cli")

# The CMU-Mocap benchmark protocol through the CLI: zero-velocity rows without
# torch (--no-model), and a tiny trained model scored on all 6 actions.
set(CMU_MOCAP ${MOTIONGEN_DATA_DIR}/prediction/cmu_mocap)
cli_test(benchmark_cmu_mocap_json 0 "walking.:..model.:null,.zero_velocity.:.0[.]40[0-9]" EMPTY
         -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} --no-model --json)
set(TINY_BENCH --arch residual --hidden 8 --epochs 1 --window-stride 40 --max-train-files 1 --threads 1)
cli_test(benchmark_cmu_mocap_model 0
         "basketball.:..model.:.[0-9].*jumping.:..model.:.[0-9].*running.:..model.:.[0-9].*soccer.:..model.:.[0-9].*walking.:..model.:.[0-9].*washwindow.:..model.:.[0-9].*.mean.:..model.:.[0-9].*protocol.:.8-sample"
         EMPTY
         -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} ${TINY_BENCH} --out ${FIX}/cmu_bench --json)
set_tests_properties(cli.benchmark_cmu_mocap_model PROPERTIES FIXTURES_SETUP cli_cmu_bench)
# A re-run reuses the saved model (and says so), --model evaluates a given file.
cli_test(benchmark_cmu_mocap_reuse 0 "trained_in_this_run.:false" "reusing .*cmu_bench/cmu_mocap[.]gen"
         -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} ${TINY_BENCH} --out ${FIX}/cmu_bench --json)
# ... but not for other settings: that is an error naming the difference.
cli_test(benchmark_cmu_mocap_reuse_other_settings 2 - "^motiongen: error: [^ ]*cmu_mocap[.]gen: the saved model was trained with other settings: --arch residual .asked dct., --layers 1 .asked 12., --hidden 8 .asked 256."
         -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} --out ${FIX}/cmu_bench --json)
cli_test(benchmark_cmu_mocap_given_model 0 "^walking$" EMPTY
         -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} --model ${FIX}/cmu_bench/cmu_mocap.gen)
set_tests_properties(cli.benchmark_cmu_mocap_reuse cli.benchmark_cmu_mocap_reuse_other_settings cli.benchmark_cmu_mocap_given_model PROPERTIES
                     FIXTURES_REQUIRED "cli_fixtures;cli_cmu_bench")
# The DCT predictor on the benchmark, and the selection on carved validation files.
# Trained data-parallel on two local ranks: rank 0 scores and says so in the JSON.
cli_test(benchmark_cmu_mocap_dct_two_ranks 0 "model_info.:[{].*.allreduce_seconds.:[0-9.e-]+,.*.global_batch.:64,.*.world_size.:2"
         EMPTY -- ${MG} launch --nproc 2 -- eval benchmark cmu-mocap --data ${CMU_MOCAP} --arch dct --layers 1 --window 10
         --epochs 1 --window-stride 40 --max-train-files 1 --threads 1 --json)
cli_test(benchmark_cmu_mocap_dct_spread_select 2 - "^motiongen: error: --world-size above 1 trains the benchmark model itself: not with --select"
         -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} --select --world-size 2 --rendezvous file:///tmp/never-store --json)
cli_test(benchmark_cmu_mocap_dct 0 "model_info.:[{].*.arch.:.dct.*.layers.:1,.*.loss.:.l2.*.window.:10"
         EMPTY -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} --arch dct --layers 1 --window 10 --loss l2 --epochs 1
         --window-stride 40 --max-train-files 1 --threads 1 --json)
cli_test(benchmark_cmu_mocap_dct_absolute 0
         "model_info.:[{].*.dct_input.:.absolute.*.short_context.:0[.]3.*.velocity_loss.:0[.]5" EMPTY
         -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} --arch dct --layers 1 --window 10 --dct-input absolute
         --velocity-loss 0.5 --short-context 0.3 --epochs 1 --window-stride 40 --max-train-files 1 --threads 1 --json)
cli_test(benchmark_cmu_mocap_dct_settings_refused_for_gru 2 - "error: .*short-context training are for the DCT predictor"
         -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} --arch residual --short-context 0.5 --epochs 1
         --window-stride 40 --max-train-files 1 --threads 1 --json)
cli_test(benchmark_cmu_mocap_select 0
         "selection.:[{].*candidates.:.*.chosen.:.[a-z].*.validation.:[{].*files.:.*train/basketball/.*the test split was not read"
         "select: chose "
         -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} --select --candidate-minutes 0.005 --max-minutes 0.005
         --epochs 1 --window-stride 40 --max-train-files 1 --val-stride 400 --threads 1 --json)
cli_test(benchmark_cmu_mocap_curve 0 "points.:.[{].epochs.:[0-9]+,.mean.:[0-9].*.minutes.:0[.]002.*.minutes.:0[.]004" EMPTY
         -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} --arch dct --layers 1 --curve 0.002,0.004
         --window-stride 40 --max-train-files 1 --val-stride 400 --threads 1 --json)
cli_test(benchmark_cmu_mocap_select_excludes 2 - "excludes --arch|--arch excludes"
         -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} --select --arch dct)
cli_gen_test(benchmark_cmu_mocap_not_a_benchmark_model 2 - "^motiongen: error: .*not a CMU-Mocap benchmark model"
         -- ${MG} eval benchmark cmu-mocap --data ${CMU_MOCAP} --model ${FIX}/walk.gen)
cli_test(benchmark_cmu_mocap_missing_data 2 - "^motiongen: error: [^ ]*basketball_1\\.txt: cannot open"
         -- ${MG} eval benchmark cmu-mocap --data ${FIX}/nowhere)
# Every long option of every subcommand's --help is documented in docs/cli.md.
add_test(NAME cli.docs_cover_help COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_docs_test.sh $<TARGET_FILE:motiongen> ${PROJECT_SOURCE_DIR}/docs/cli.md)
set_tests_properties(cli.docs_cover_help PROPERTIES LABELS "cli")

# Rigs: skeleton maps and retargeting (the shared third-party BVH files).
set(RIGS ${MOTIONGEN_DATA_DIR}/third-party)
set(CMU6 "walk,slow walk,run,run/jog,jump,forward jump")
cli_test(info_rig 0 "\"rig\":\"cmu-bvh\"" EMPTY -- ${MG} info ${RIGS}/xia-rest.bvh --json)
cli_test(info_rig_pymo 0 "^rig: +pymo-23" EMPTY -- ${MG} info ${RIGS}/pymo-AV_8Walk_Meredith_HVHA_Rep1.bvh)
cli_test(retarget_print_map 0 "^lfemur LeftUpLeg$" EMPTY -- ${MG} retarget --print-map cmu-bvh)
cli_test(retarget_no_map_fits 2 - "odd_rig\\.bvh: no built-in skeleton map fits .*'Hips'.*--map FILE" --absent ${FIX}/odd.amc
         -- ${MG} retarget ${FIX}/odd_rig.bvh --to ${FIX}/35.asf -o ${FIX}/odd.amc)
cli_test(retarget_map_names_missing_joint 2 - "odd_rig\\.map:3: the rig has no joint 'LeftUpperLeg'" --absent ${FIX}/odd.amc
         -- ${MG} retarget ${FIX}/odd_rig.bvh --to ${FIX}/35.asf --map ${FIX}/odd_rig.map -o ${FIX}/odd.amc)
cli_test(retarget_xia_onto_asf 0 "\"frames_read\":327.*\"frames_written\":327.*\"rig\":\"cmu-bvh\".*\"unmapped_bones\":\\[\\].*\"up\":\"y\"" EMPTY
         -- ${MG} retarget ${RIGS}/xia-neutral_01_000.bvh --to ${FIX}/35.asf -o ${FIX}/xia_walk.amc --json)
cli_test(retarget_mixamo 0 "\"rig\":\"mixamo\".*\"rig_units\":\"centimetres\".*\"unmapped_bones\":..upperneck" EMPTY
         -- ${MG} retarget ${CLIP} --to ${FIX}/mixamo_rest.bvh -o ${FIX}/walk_mixamo.bvh --json)
set_tests_properties(cli.retarget_mixamo PROPERTIES FIXTURES_SETUP cli_mixamo)
add_test(NAME cli.discriminator_train_cmu6
         COMMAND ${EXPECT} 0 "^wrote " EMPTY --
                 ${MG} discriminator train --manifest ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv --styles ${CMU6} -o ${FIX}/cmu6.disc --threads 2 --auto off)
set_tests_properties(cli.discriminator_train_cmu6 PROPERTIES FIXTURES_REQUIRED cli_fixtures FIXTURES_SETUP cli_cmu6 LABELS "cli")
function(cli_cmu6_test name)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_cmu6" LABELS "cli")
endfunction()
# The model holds its training skeleton: the rigs need no --asf.
# The Xia files hold no head, finger or thumb motion: those bones leave the vote (static_bones).
cli_cmu6_test(recognize_xia_walk 0 "\"nearest_style\":\"(walk|slow walk)\".*\"rig\":\"cmu-bvh\".*\"static_bones\":..head.,.lfingers.,.lthumb.,.rfingers.,.rthumb..," EMPTY
              -- ${MG} recognize ${FIX}/cmu6.disc ${RIGS}/xia-neutral_01_000.bvh --json)
cli_cmu6_test(recognize_xia_run 0 "\"style\":\"(run|run/jog)\"" EMPTY -- ${MG} recognize ${FIX}/cmu6.disc ${RIGS}/xia-angry_13_000.bvh --json)
cli_cmu6_test(recognize_pymo_walk 0 "\"nearest_style\":\"(walk|slow walk)\".*\"rig\":\"pymo-23\".*\"unmapped_bones\":\\[\"lowerback\",\"thorax\",\"lowerneck\",\"upperneck\"\\]" EMPTY
              -- ${MG} recognize ${FIX}/cmu6.disc ${RIGS}/pymo-AV_8Walk_Meredith_HVHA_Rep1.bvh --json)
add_test(NAME cli.recognize_mixamo_walk COMMAND ${EXPECT} 0 "\"rig\":\"mixamo\".*\"style\":\"walk\"" EMPTY
         -- ${MG} recognize ${FIX}/cmu6.disc ${FIX}/walk_mixamo.bvh --json)
set_tests_properties(cli.recognize_mixamo_walk PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_cmu6;cli_mixamo" LABELS "cli")
# A CMU trial written as a CMU-as-BVH file: the same style, distances within 5 %.
cli_cmu6_test(recognize_cmu_as_bvh 0 "^same style walk" EMPTY -- sh -c "${MG} retarget ${MOTIONGEN_DATA_DIR}/cmu/02/02_01.amc --to ${RIGS}/xia-rest.bvh -o ${FIX}/02_01_xia.bvh >/dev/null && ${MG} recognize ${FIX}/cmu6.disc ${MOTIONGEN_DATA_DIR}/cmu/02/02_01.amc --json > ${FIX}/amc.json && ${MG} recognize ${FIX}/cmu6.disc ${FIX}/02_01_xia.bvh --json > ${FIX}/bvh.json && python3 ${CMAKE_CURRENT_SOURCE_DIR}/same_recognition.py ${FIX}/amc.json ${FIX}/bvh.json 0.05")
cli_test(recognize_rig_old_model 2 - "xia-rest\\.bvh: the model holds no skeleton.*--asf" --
         ${MG} recognize ${PROJECT_SOURCE_DIR}/tests/fixtures/models/disc_v2_57e4a95.disc ${RIGS}/xia-rest.bvh)
# generate and repair on a rig's clip: the output in the rig.
add_test(NAME cli.generate_rig_seed COMMAND ${EXPECT} 0 "\"frames_generated\":60.*\"frames_read\":327.*\"frames_written\":387.*\"rig\":\"cmu-bvh\"" EMPTY
         -- ${MG} generate ${FIX}/walk.gen --seed-clip ${RIGS}/xia-neutral_01_000.bvh --frames 60 -o ${FIX}/xia_gen.bvh --json)
set_tests_properties(cli.generate_rig_seed PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_gen" LABELS "cli")
add_test(NAME cli.repair_rig COMMAND ${EXPECT} 0 "^outside the repair: equal" EMPTY
         -- sh -c "${MG} repair ${FIX}/walk.gen ${RIGS}/xia-neutral_01_000.bvh --missing LeftArm,lradius --frames 100-120 -o ${FIX}/xia_rep.bvh >/dev/null && python3 ${CMAKE_CURRENT_SOURCE_DIR}/bvh_same_except.py ${RIGS}/xia-neutral_01_000.bvh ${FIX}/xia_rep.bvh 100-120 LeftArm,LeftForeArm 0.002")
set_tests_properties(cli.repair_rig PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_gen" LABELS "cli")
# run on the PyMO walk (another rig) and on the 30-fps PFNN clip: continued in their own rigs and rates.
add_test(NAME cli.run_pymo_in_its_rig COMMAND ${EXPECT} 0 "^23 joints, 1304 frames, 120 fps$" -
         -- sh -c "rm -rf ${FIX}/rigbank && mkdir -p ${FIX}/rigbank && cp ${FIX}/walk.gen ${FIX}/rigbank/ && ${MG} run ${RIGS}/pymo-AV_8Walk_Meredith_HVHA_Rep1.bvh --discriminator ${FIX}/cmu6.disc --bank ${FIX}/rigbank --frames 240 --style walk -o ${FIX}/pymo_cont.bvh >/dev/null && ${MG} info ${FIX}/pymo_cont.bvh --json | python3 -c \"import json,sys; j=json.load(sys.stdin); print(j['bones'], 'joints,', j['frames'], 'frames,', int(j['fps']), 'fps')\"")
set_tests_properties(cli.run_pymo_in_its_rig PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_gen;cli_cmu6" LABELS "cli")
add_test(NAME cli.run_pfnn_at_its_rate COMMAND ${EXPECT} 0 "\"fps\":30.0.*\"frames_generated\":60.*\"frames_read\":60.*\"frames_written\":120" -
         -- sh -c "rm -rf ${FIX}/rigbank2 && mkdir -p ${FIX}/rigbank2 && cp ${FIX}/walk.gen ${FIX}/rigbank2/ && ${MG} run ${RIGS}/fairmotion-pfnn_hierarchy.bvh --discriminator ${FIX}/cmu6.disc --bank ${FIX}/rigbank2 --frames 60 --style walk -o ${FIX}/pfnn_cont.bvh --json")
set_tests_properties(cli.run_pfnn_at_its_rate PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_gen;cli_cmu6" LABELS "cli")

# The nested protocol end to end on a small HDM05 manifest (quick grid).
add_test(NAME cli.eval_discriminator_nested
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/nested_eval.sh ${MG} ${MOTIONGEN_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/nested)
set_tests_properties(cli.eval_discriminator_nested PROPERTIES LABELS "cli" TIMEOUT ${long_timeout})
# discriminator train --auto where a style has a single clip: the fallback is stated.
add_test(NAME cli.discriminator_train_auto_single_clip
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train_auto_single_clip.sh ${MG} ${MOTIONGEN_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/single_clip)
set_tests_properties(cli.discriminator_train_auto_single_clip PROPERTIES LABELS "cli")
