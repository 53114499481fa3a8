# The command line: exit statuses and messages users and scripts rely on.
set(app $<TARGET_FILE:deltasph>)
set(tg ${PROJECT_SOURCE_DIR}/cases/taylor_green.toml)
set(work ${CMAKE_CURRENT_BINARY_DIR})
set(here ${CMAKE_CURRENT_SOURCE_DIR})

# expect_status.sh runs the command and passes only if its exit status is exactly the
# expected one AND its output (stdout and stderr, matched as one string with grep -Ez,
# so .* spans lines) matches the regular expression. Not PASS_REGULAR_EXPRESSION: with
# it ctest ignores the exit status.
function(expect_status name status regex)
  add_test(NAME "app: ${name}" COMMAND sh ${here}/expect_status.sh ${status} "${regex}" -- ${ARGN})
endfunction()

expect_status("--help prints the usage" 0 "Usage:.*deltasph run" ${app} --help)
expect_status("--version" 0 "deltasph ${PROJECT_VERSION}" ${app} --version)
# docs/case-file.md is what `deltasph keys` prints from the schema: regenerate it with
# `deltasph keys > docs/case-file.md` when a key changes.
add_test(NAME "app: docs/case-file.md is the schema's reference as deltasph keys prints it"
         COMMAND sh -c "\"$0\" keys | cmp - \"$1\"" ${app} ${PROJECT_SOURCE_DIR}/docs/case-file.md)
expect_status("keys with an argument exits 1" 1 "keys takes no argument" ${app} keys ${tg})
expect_status("an unknown .vtu compression exits 1 naming the key and the known ones" 1
              "output.vtu_compression.*unknown compression 'gzip' .known: zlib, lz4, lzma, none."
              ${app} check ${tg} --set output.vtu_compression=\"gzip\")
expect_status("unknown key exits 1 naming it" 1 "--set fluid.nuu: unknown key" ${app} check ${tg} --set fluid.nuu=1)
expect_status("missing case file exits 1" 1 "nope.toml: cannot open" ${app} check ${work}/nope.toml)
expect_status("negative dx exits 1" 1 "resolution.dx: must be positive" ${app} run ${tg} --set resolution.dx=-0.1 --out ${work}/neg)
expect_status("unknown option exits 1" 1 "unknown option --frobnicate" ${app} run --frobnicate)
expect_status("check prints counts and cost" 0 "10000 fluid.*dt = .*cost" ${app} check ${tg})
expect_status("check names the pair loops' instruction set, DELTASPH_ISA's when set" 0
              "pair loops: baseline \\(this CPU runs baseline"
              env DELTASPH_ISA=baseline ${app} check ${tg})
expect_status("an unknown DELTASPH_ISA exits 1 naming it and the sets" 1
              "DELTASPH_ISA=sse9: not an instruction set this build and CPU run; one of baseline"
              env DELTASPH_ISA=sse9 ${app} run ${tg} --out ${work}/isa)
expect_status("check shows the scheme's shifting, delta_plus by default" 0 "scheme: shifting = delta_plus, corner_continuity = body, wall_transport = no_penetration, surface_cells = split, viscous_operator = monaghan, viscous_extension = noslip_mirror"
              ${app} check ${tg})
expect_status("check shows the paper's scheme where the case names it" 0 "scheme: shifting = none, corner_continuity = mirror, wall_transport = fluid, surface_cells = whole, viscous_operator = monaghan, viscous_extension = u0m"
              ${app} check ${tg} --set scheme.shifting=none --set scheme.corner_continuity=mirror --set scheme.wall_transport=fluid --set scheme.surface_cells=whole --set scheme.viscous_extension=u0m)
expect_status("check shows Morris's viscous operator where the case names it" 0 "viscous_operator = morris,"
              ${app} check ${tg} --set scheme.viscous_operator=morris)
expect_status("an unknown viscous operator exits 1 with the known ones" 1
              "scheme.viscous_operator.*unknown viscous operator 'brookshaw' [(]known: monaghan, morris[)]"
              ${app} check ${tg} --set scheme.viscous_operator=brookshaw)
expect_status("an unknown surface cells exits 1 with the known ones" 1
              "scheme.surface_cells.*unknown surface cells 'half' [(]known: split, whole[)]"
              ${app} check ${tg} --set scheme.surface_cells=half)
expect_status("an unknown corner continuity exits 1 with the known ones" 1
              "scheme.corner_continuity.*unknown corner continuity 'free' [(]known: body, mirror[)]"
              ${app} check ${tg} --set scheme.corner_continuity=free)
expect_status("an unknown wall transport exits 1 with the known ones" 1
              "scheme.wall_transport.*unknown wall transport 'slip' [(]known: no_penetration, fluid[)]"
              ${app} check ${tg} --set scheme.wall_transport=slip)
# A case that names no background pressure gets the flow's default, and check says why;
# one that names it keeps it.
expect_status("check prints the default background pressure and why" 0
              "p_background = 1.92733 Pa [(]default: rho0 [[]1.5 [(]U / [(]1 - b[)][)]\\^2 [+] a l[]] for body 'wing': U = 1 m/s.*b = 0.0674718 its blockage"
              ${app} check ${PROJECT_SOURCE_DIR}/cases/naca0012.toml)
expect_status("check prints a given background pressure as given" 0
              "p_background = 0.5 Pa [(]given in the case[)]"
              ${app} check ${PROJECT_SOURCE_DIR}/cases/naca0012.toml --set fluid.p_background=0.5)
expect_status("an unknown shifting exits 1 with the known ones" 1
              "scheme.shifting.*unknown shifting 'lind' [(]known: none, delta_plus[)]"
              ${app} check ${tg} --set scheme.shifting=lind)

# Geometry reaches the command: counts per solid, and refusals naming the file.
set(cases ${PROJECT_SOURCE_DIR}/cases)
expect_status("check builds a polygon body and the walls" 0 "solid wing .* body nodes.*solid walls" ${app} check ${cases}/naca0012.toml)
expect_status("check builds an STL body" 0 "solid prism .* ghosts" ${app} check ${cases}/square_prism.toml)
expect_status("check reads the spun cylinder's motion table" 0 "case cylinder_strouhal .*valid.*steps: 2145 to t = 19.5 s"
              ${app} check ${cases}/cylinder_strouhal.toml)
expect_status("a self-intersecting polygon exits 1 naming the file" 1 "bowtie.poly.*intersect" ${app} check ${CMAKE_CURRENT_SOURCE_DIR}/data/bowtie.toml)
expect_status("a probe inside a body exits 1 naming the probe, the point and the body" 1
              "probe 'cut': its point 1 of 5, [(]1.5, 1.5[)] m, lies inside body 'cylinder'"
              ${app} check ${CMAKE_CURRENT_SOURCE_DIR}/data/probe_in_body.toml)
expect_status("a body outside the tank exits 1" 1 "not inside the tank" ${app} check ${cases}/square_prism.toml --set body[0].center=[0.2,2])
# A motion that carries the body into the wall before time.end: the cylinder's front
# comes within 2h = 0.2 of x = 22 after tU/D = 19.8 (after the ramp its centre is at
# 1.5 + t), at the first step after it, so check and run both refuse tU/D = 30 before
# anything runs.
expect_status("a body carried out of the tank is refused by check, naming the time" 1
              "body 'cylinder': its motion carries it within the kernel support 2h = 0.2 m of the tank's wall x = 22 at t = 19.809[0-9]* s"
              ${app} check ${cases}/cylinder.toml --set time.end=30)
expect_status("a body carried out of the tank is refused by run before it starts" 1
              "wall x = 22 at t = 19.809[0-9]* s"
              ${app} run ${cases}/cylinder.toml --set time.end=30 --out ${work}/leaves)
# A cylinder 0.1 D above the floor: 2h = 0.2 D at D/dx = 20 would put the mirror nodes of
# its ghosts inside the floor; refused with the resolution that resolves the gap.
expect_status("a body within 2h of a wall is refused naming the gap and the resolution" 1
              "body 'cylinder': it lies 0.1 m from the tank's wall y = 0, closer than the kernel support 2h = 0.2 m.*resolution.D_over_dx >= 40"
              ${app} check ${cases}/cylinder.toml --set body[0].center=[2.0,0.6])
expect_status("a body 2h from a wall at the resolution named is accepted" 0 "valid"
              ${app} check ${cases}/cylinder.toml --set body[0].center=[2.0,0.6] --set resolution.D_over_dx=40)

# The convergence study in miniature: two resolutions of the moving cylinder over the
# start, each in its own folder, and convergence.csv with a finite observed order and
# each body's force coefficients.
add_test(NAME "app: convergence runs each resolution and writes the observed orders"
         COMMAND bash ${here}/convergence.sh ${app} ${cases}/cylinder.toml ${work}/convergence)

# Outputs against answers physics and arithmetic fix: a uniform stream's probes (CSV and
# HDF5) and ledger, a body's Cp and Cf in fluid at rest, a body's buoyancy in its surface
# file, body/*.vtu, forces.csv, summary.json and analysis.json, analyse's exit status on a
# window without samples (body/*.vtu read with VTK where the tests have it).
set(vtu_reader "")
if(TARGET vtu_rows)
  set(vtu_reader $<TARGET_FILE:vtu_rows>)
endif()
add_test(NAME "app: known answers: a uniform stream, a body at rest, Archimedes' buoyancy, statistics by arithmetic"
         COMMAND bash ${here}/known_answers.sh ${app} ${cases} ${work}/known_answers ${vtu_reader})

# --reuse reads a finished run of the same resolved case back instead of running it again:
# the second study reuses both folders and writes the same convergence.csv byte for byte;
# a changed case (time.end) is run again.
add_test(NAME "app: convergence --reuse keeps finished runs of the same case and reruns others"
         COMMAND sh -c "rm -rf \"$2\" && \"$0\" convergence \"$1\" --resolutions 8,10 --set time.end=0.3 --out \"$2\" &&
                        cp \"$2/convergence.csv\" \"$2/first.csv\" &&
                        \"$0\" convergence \"$1\" --resolutions 8,10 --set time.end=0.3 --out \"$2\" --reuse 2> \"$2/reuse.log\" &&
                        test $(grep -c 'reusing the finished run' \"$2/reuse.log\") -eq 2 &&
                        cmp \"$2/first.csv\" \"$2/convergence.csv\" &&
                        \"$0\" convergence \"$1\" --resolutions 8,10 --set time.end=0.2 --out \"$2\" --reuse 2> \"$2/rerun.log\" &&
                        ! grep -q 'reusing' \"$2/rerun.log\""
                 ${app} ${cases}/cylinder.toml ${work}/convergence_reuse)

# The force statistics: a run prints them and puts them in summary.json; analyse reads
# the run's case.toml and forces.csv back and gives the same figures, text for text (the
# JSON blocks compared without their trailing commas), and redraws png/forces.png;
# --window picks another window.
add_test(NAME "app: analyse reproduces the run's force statistics exactly"
         COMMAND sh -c "rm -rf \"$2\" && \"$0\" run \"$1\" --set resolution.D_over_dx=8 --set time.end=3 --set time.vtu_every=0 --set time.png_every=0 --out \"$2\" > \"$2.run.txt\" &&
                        rm \"$2/png/forces.png\" && \"$0\" analyse \"$2\" > \"$2.analyse.txt\" &&
                        grep -q 'forces over t in .1.5' \"$2.run.txt\" && cmp \"$2.run.txt\" \"$2.analyse.txt\" &&
                        sed -n '/\"force_statistics\"/,/^  }/p' \"$2/summary.json\" | sed 's/,$//' > \"$2.s\" &&
                        sed -n '/\"force_statistics\"/,/^  }/p' \"$2/analysis.json\" | sed 's/,$//' > \"$2.a\" &&
                        grep -q Cl_frequency_Hz \"$2.s\" && cmp \"$2.s\" \"$2.a\" && test -s \"$2/png/forces.png\" &&
                        \"$0\" analyse \"$2\" --window 0.5,2.5 | grep -q 'forces over t in .0[.][5-9][0-9]*, 2[.]'"
                 ${app} ${cases}/cylinder.toml ${work}/analyse)
expect_status("analyse of a folder that is not a run exits 1" 1 "nope: not a run folder"
              ${app} analyse ${work}/nope)
expect_status("analyse with a reversed window exits 1" 1 "--window needs T0,T1 with 0 <= T0 < T1, got '3,1'"
              ${app} analyse ${work}/analyse --window 3,1)
# Every sub-command's refusals: exit 1 with the reason, before anything runs.
expect_status("no command exits 1" 1 "no command given .try deltasph --help." ${app})
expect_status("an unknown command exits 1 naming it" 1 "unknown command 'simulate'" ${app} simulate ${tg})
expect_status("check without a case file exits 1" 1 "check needs a CASE.toml" ${app} check)
expect_status("check with an option of another command exits 1" 1 "--window goes with the analyse command"
              ${app} check ${tg} --window 1,2)
expect_status("run with a restart that is not there exits 1 naming it" 1 "nope.h5"
              ${app} run --restart ${work}/nope.h5)
expect_status("--threads 0 exits 1" 1 "--threads needs a positive integer, got '0'" ${app} check ${tg} --threads 0)
expect_status("analyse without a folder exits 1" 1 "analyse needs a RUN_DIR" ${app} analyse)
expect_status("convergence without resolutions exits 1" 1 "convergence needs --resolutions with at least two D/dx"
              ${app} convergence ${cases}/cylinder.toml)
expect_status("convergence with resolutions that do not increase exits 1" 1
              "--resolutions must increase, coarsest first" ${app} convergence ${cases}/cylinder.toml --resolutions 20,10)
expect_status("convergence with a negative resolution exits 1" 1 "--resolutions needs positive numbers"
              ${app} convergence ${cases}/cylinder.toml --resolutions -10,20)
add_test(NAME "app: convergence with an unknown key exits 1 naming it, with nothing written"
         COMMAND sh -c "rm -rf \"$2\"; sh \"$3\" 1 'fluid.nuu: unknown key' -- \"$0\" convergence \"$1\" --resolutions 8,10 --set fluid.nuu=1 --out \"$2\" && test ! -e \"$2\""
                 ${app} ${cases}/cylinder.toml ${work}/conv_bad ${here}/expect_status.sh)
expect_status("--reuse with run exits 1" 1 "--reuse goes with the convergence command" ${app} run ${tg} --reuse)

# Entry into a body is warned about once per episode, with where and when, and the
# episodes are counted in summary.json: the coarse cylinder (D/dx = 8, the default p_b of
# its flow) lets single particles in at its front (measured: at tU/D = 2.3, 3.9, 5.9).
add_test(NAME "app: each entry episode is warned about once and counted in summary.json"
         COMMAND sh -c "rm -rf \"$2\" && \"$0\" run \"$1\" --set resolution.D_over_dx=8 --set fluid.p_background=3.34375 --set time.end=6 --set time.vtu_every=0 --set time.png_every=0 --out \"$2\" 2> \"$2.log\" &&
                        warned=$(grep -c 'fluid particles entered body .cylinder. by t = .* s, the deepest .* dx below its surface at' \"$2.log\") &&
                        counted=$(tr -d ' \\n' < \"$2/summary.json\" | grep -o '\"entry_episodes\":[0-9]*' | cut -d: -f2) &&
                        echo \"warned $warned, counted $counted\" && test \"$warned\" -ge 1 && test \"$warned\" -eq \"$counted\""
                 ${app} ${cases}/cylinder.toml ${work}/entry)

# With the solver's defaults (delta_plus shifting, the flow's background pressure) bodies
# hold their fluid: none deeper than 0.5 dx at any ledger sample, no mirror node without
# fluid. Measured: the square (four 90-degree corners) at D/dx = 30 nothing inside; the
# paper's cylinder at D/dx = 8 nothing inside (the paper's scheme: 9 entries, 2.97 dx
# deep, at its front), at D/dx = 10 two grazing particles, 0.049 dx.
# The square's pressure drag, started smoothly (its case's erf start), has no acoustic
# noise: measured 5.9 % about its mean over 0.5 D/U (16.6 % started by a linear ramp).
add_test(NAME "app: the defaults hold a square's fluid (90-degree corners, D/dx = 30, to tU/D = 5), its drag without acoustic noise"
         COMMAND sh -c "DRAG_NOISE_BELOW=0.10 bash \"$0\" \"$1\" \"$2\" \"$3\" --threads 2"
                 ${here}/solids_hold.sh ${app} ${cases}/square.toml ${work}/square_holds)
add_test(NAME "app: the defaults hold the cylinder's fluid at D/dx = 8 and 10 to tU/D = 18"
         COMMAND sh -c "bash \"$0\" \"$1\" \"$2\" \"$3\"8 --set resolution.D_over_dx=8 --set trackers.spacing=0.2 --threads 2 &&
                        bash \"$0\" \"$1\" \"$2\" \"$3\"10 --set resolution.D_over_dx=10 --set trackers.spacing=0.2 --threads 2"
                 ${here}/solids_hold.sh ${app} ${cases}/cylinder.toml ${work}/cylinder_holds)
# Thin ends, whose radius of curvature is about a particle spacing or less: the paper's
# ellipse at D/dx = 16 (ends of radius 1.3 dx) to tU/D = 25 and the NACA 0012's nose
# (0.44 dx at chord/dx = 40) to tU/c = 3. Measured: deepest 0.21 dx and 0.016 dx, no
# entry; with scheme.wall_transport = fluid 0.67 dx (18 entries) and 0.77 dx (17 by tU/c = 6).
add_test(NAME "app: the defaults hold the fluid at thin ends: the ellipse at D/dx = 16 to tU/D = 25, the NACA 0012 at chord/dx = 40"
         COMMAND sh -c "bash \"$0\" \"$1\" \"$2\" \"$3\"16 --set resolution.D_over_dx=16 --set trackers.spacing=0.2 --threads 2 &&
                        bash \"$0\" \"$1\" \"$4\" \"$3\"naca --set time.end=3 --threads 2"
                 ${here}/solids_hold.sh ${app} ${cases}/ellipse.toml ${work}/thin_ends_hold ${cases}/naca0012.toml)
# Concave notches, where the fluid sees the ghosts of two arms: a five-pointed star
# (tips of 38 degrees, notches opening 110 degrees) started like the square, D/dx = 20,
# to tU/D = 5. Measured: deepest 0.0002 dx, no entry; with noslip_mirror's u_g^V at the
# ghosts split between two faces (instead of the body's velocity) 1.96 dx into a notch.
add_test(NAME "app: the defaults hold a star's fluid in its concave notches (D/dx = 20, to tU/D = 5)"
         COMMAND bash ${here}/solids_hold.sh ${app} ${here}/data/star.toml ${work}/star_holds --threads 2)
# An L-shaped body's one concave corner, facing the motion, D/dx = 20, to tU/D = 5: no
# particle deeper than 0.01 dx (at its flat faces the walls' transport takes out every
# motion into the surface). Measured 2026-12-23: 0.0 dx, no sample with fluid inside;
# with the paper's wall transport (fluid) 0.028 dx, one sample.
add_test(NAME "app: the defaults hold an L-shaped body's fluid in its concave corner (D/dx = 20, to tU/D = 5)"
         COMMAND sh -c "DEEPEST_BELOW=0.01 bash \"$0\" \"$1\" \"$2\" \"$3\" --threads 2"
                 ${here}/solids_hold.sh ${app} ${here}/data/lshape.toml ${work}/lshape_holds)
set_tests_properties("app: the defaults hold a square's fluid (90-degree corners, D/dx = 30, to tU/D = 5), its drag without acoustic noise"
                     "app: the defaults hold a star's fluid in its concave notches (D/dx = 20, to tU/D = 5)"
                     "app: the defaults hold an L-shaped body's fluid in its concave corner (D/dx = 20, to tU/D = 5)"
                     "app: the defaults hold the cylinder's fluid at D/dx = 8 and 10 to tU/D = 18"
                     "app: the defaults hold the fluid at thin ends: the ellipse at D/dx = 16 to tU/D = 25, the NACA 0012 at chord/dx = 40"
                     PROPERTIES PROCESSORS 2 TIMEOUT 900)

# A run writes particles.pvd and body.pvd listing every .vtu it wrote, at time.vtu_every,
# the bodies with their surface distributions, one surface CSV a body frame (from the
# front stagnation point, theta = 0, on) and one surface plot a picture.
add_test(NAME "app: run writes ParaView series of particles and bodies, and the surface files"
         COMMAND sh -c "\"$0\" run \"$1\" --set resolution.D_over_dx=8 --set time.end=0.2 --set time.vtu_every=0.1 --set time.png_every=0.1 --out \"$2\" &&
                        test $(grep -c '<DataSet' \"$2/particles.pvd\") -eq 3 &&
                        test $(ls \"$2/particles\" | grep -c '^particles_00000[0-2].vtu$') -eq 3 &&
                        test $(grep -c '<DataSet' \"$2/body.pvd\") -eq 3 &&
                        grep -q 'timestep=\"0.2\"' \"$2/particles.pvd\" &&
                        grep -q 'Name=\"Cp\"' \"$2/body/body_000002.vtu\" && grep -q 'Name=\"Cf\"' \"$2/body/body_000002.vtu\" &&
                        test $(ls \"$2/surface\" | grep -c '^cylinder_00000[0-2].csv$') -eq 3 &&
                        head -1 \"$2/surface/cylinder_000002.csv\" | grep -qx 's,theta,x,y,Cp,Cf' &&
                        sed -n 2p \"$2/surface/cylinder_000002.csv\" | grep -q '^0,0,' &&
                        test -s \"$2/png/surface_000002.png\""
                 ${app} ${cases}/cylinder.toml ${work}/series)

# A body carried through a periodic side: the wake case's cylinder started 1.5 D before
# the side x = 20 crosses it at tU/D ~ 1.5 and goes on; its outline and surface files are
# drawn where its fluid is (centre 20.5 - 20 = 0.5 at tU/D = 2.5, front node at x = 1).
add_test(NAME "app: a body crosses a periodic side and its surface files follow it"
         COMMAND sh -c "rm -rf \"$2\" && \"$0\" run \"$1\" --set resolution.D_over_dx=8 --set body[0].center=[18.5,2.5] --set time.end=2.5 --set time.vtu_every=2.5 --set time.png_every=0 --out \"$2\" > /dev/null &&
                        awk -F, 'NR == 2 { ok = ($3 > 0.9 && $3 < 1.1) } END { exit !ok }' \"$2/surface/cylinder_000001.csv\""
                 ${app} ${cases}/cylinder_wake.toml ${work}/periodic_body)

# summary.json says how much of the wall time went into writing: frames were written,
# so their time is positive, and the share lies in (0, 1).
add_test(NAME "app: summary.json splits off the time spent writing outputs"
         COMMAND sh -c "\"$0\" run \"$1\" --set resolution.D_over_dx=8 --set time.end=0.2 --set time.vtu_every=0.1 --out \"$2\" &&
                        tr -d ' \\n' < \"$2/summary.json\" | grep -o '\"output_wall_time_s\":{[^}]*}' |
                        awk -F'[:,}]' '{ ok = $3 > 0 && $NF == \"\" && $(NF-1) > 0 && $(NF-1) < 1 } END { exit !ok }'"
                 ${app} ${cases}/cylinder.toml ${work}/output_times)

# The frames read by meshio (pure Python, not VTK's reader) with the default compression:
# a uniform stream's particles and a tracker frame as physics fixes them; lz4 refused.
add_test(NAME "app: meshio reads the .vtu frames of the default compression, a uniform stream's values in them"
         COMMAND bash ${here}/meshio_reads.sh ${app} ${here}/data ${work}/meshio)

# check --out writes the initial scene: one frame of fluid and ghosts with mirror nodes.
add_test(NAME "app: check --out writes the initial scene for ParaView"
         COMMAND sh -c "\"$0\" check \"$1\" --set resolution.D_over_dx=8 --out \"$2\" &&
                        test $(grep -c '<DataSet' \"$2/particles.pvd\") -eq 1 &&
                        grep -q 'Name=\"mirror_node\"' \"$2/particles/particles_000000.vtu\" &&
                        test -f \"$2/body/body_000000.vtu\""
                 ${app} ${cases}/cylinder.toml ${work}/scene)

# Pictures at each frame, with no X display: png/vorticity_NNNNNN.png of render.size,
# the trackers, and the ledger plots at the end.
add_test(NAME "app: run draws vorticity pictures of render.size without a display"
         COMMAND sh -c "unset DISPLAY; \"$0\" run \"$1\" --set resolution.D_over_dx=8 --set time.end=0.1 --set time.vtu_every=0.1 --set render.size=[800,200] --out \"$2\" &&
                        f=\"$2/png/vorticity_000001.png\" && test -f \"$f\" &&
                        test -s \"$2/png/trackers_000001.png\" && test -s \"$2/png/powers.png\" && test -s \"$2/png/energy.png\" &&
                        test \"$(od -An -tu1 -j16 -N8 \"$f\" | awk '{print $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}')\" = '800 200'"
                 ${app} ${cases}/cylinder.toml ${work}/pictures)

# Checkpoints: a restart from a mid-run checkpoint and a restart after SIGTERM both give
# the uninterrupted run's files byte for byte (PNG pictures and summary.json's counters
# included); damaged and foreign checkpoints exit 1. The script's exit status decides.
add_test(NAME "app: restarts reproduce the uninterrupted run bit for bit, SIGTERM included"
         COMMAND bash ${here}/restart.sh ${app} ${cases}/cylinder.toml ${work}/restart)
# The default scheme under gravity with stored values: a square's mean forces, its lift
# Archimedes' buoyancy, the balance closed.
add_test(NAME "app: stored values of the default scheme under gravity (a square), its mean lift the buoyancy"
         COMMAND bash ${here}/stored_values.sh ${app} ${here}/data/square_gravity.toml ${work}/stored_values)
add_test(NAME "app: restarts of the default scheme under gravity (a square) reproduce the uninterrupted run"
         COMMAND bash ${here}/restart.sh ${app} ${here}/data/square_gravity.toml ${work}/restart_gravity)

# Ctrl-C: SIGINT after the first checkpoint exits 130 with a checkpoint of the step it
# stopped at, and the restart from it ends with the uninterrupted run's ledger.csv.
add_test(NAME "app: SIGINT exits 130 with a checkpoint that restarts to the uninterrupted run"
         COMMAND bash ${here}/signal.sh ${app} ${cases}/cylinder.toml ${work}/sigint)

# A whole run with ghosts at --threads 1 and --threads 2: the same files byte for byte.
add_test(NAME "app: a run at --threads 1 and --threads 2 writes the same files byte for byte"
         COMMAND bash ${here}/threads.sh ${app} ${cases}/cylinder.toml ${work}/threads)

# Under mpirun, 2 and 3 ranks of one thread: the files of one process byte for byte (the
# cylinder, the Taylor-Green box, the ellipse), a restart on 2 ranks from a 3-rank
# checkpoint, bad input (exit 1) and a divergence (exit 2).
if(DELTASPH_HAVE_MPI)
  add_test(NAME "app: mpirun -np 2 and 3 write one process's files byte for byte"
           COMMAND bash ${here}/ranks.sh ${app} ${cases} ${work}/ranks ${MPIEXEC_EXECUTABLE}
                   $<TARGET_FILE:vtu_rows>)
  set_tests_properties("app: mpirun -np 2 and 3 write one process's files byte for byte"
                       PROPERTIES PROCESSORS 2 TIMEOUT 900)
endif()

# Open sides: a restart from a checkpoint taken while particles come in, 2 and 3 ranks
# (with MPI), check's lines and the refusals of bad open sides.
if(DELTASPH_HAVE_MPI)
  set(open_ranks ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:vtu_rows>)
endif()
add_test(NAME "app: open sides restart bit for bit while particles come in, on 1, 2 and 3 ranks; bad ones are refused"
         COMMAND bash ${here}/open_sides.sh ${app} ${cases} ${work}/open_sides ${open_ranks})
set_tests_properties("app: open sides restart bit for bit while particles come in, on 1, 2 and 3 ranks; bad ones are refused"
                     PROPERTIES PROCESSORS 2 TIMEOUT 900)

# Schäfer-Turek 2D-1 at D/dx = 10 and 20 against the benchmark: c_D within 3 % at both,
# c_D and Delta p converge to it at about first order, L_a guarded (about 3 minutes on
# 2 cores).
add_test(NAME "app: Schäfer-Turek 2D-1: c_D within 3 % at D/dx = 10 and 20, c_D and Delta p converge to the benchmark"
         COMMAND bash ${here}/schaefer_turek.sh ${app} ${cases} ${work}/schaefer_turek)
set_tests_properties("app: Schäfer-Turek 2D-1: c_D within 3 % at D/dx = 10 and 20, c_D and Delta p converge to the benchmark"
                     PROPERTIES PROCESSORS 2 TIMEOUT 1200)

# The in-line oscillating cylinder (KC = 5, Re = 100, D/dx = 16): Morison's inertia
# coefficient against Dütsch et al. and the linear theory (about 2.5 minutes on 2 cores).
add_test(NAME "app: the oscillating cylinder's Morison inertia coefficient within 5 % of Dütsch et al. and of Wang's theory"
         COMMAND bash ${here}/oscillating_cylinder.sh ${app} ${cases}/cylinder_oscillating.toml ${work}/oscillating_cylinder)
set_tests_properties("app: the oscillating cylinder's Morison inertia coefficient within 5 % of Dütsch et al. and of Wang's theory"
                     PROPERTIES PROCESSORS 2 TIMEOUT 900)

# A run driven to divergence (the body at 20 U crushes the fluid) exits 2 and keeps
# its last good checkpoint, which a restart reads, diverging again the same way (exit 2).
add_test(NAME "app: a diverging run exits 2 and keeps its last good checkpoint"
         COMMAND bash ${here}/diverging.sh ${app} ${cases}/cylinder.toml ${work}/diverging)
