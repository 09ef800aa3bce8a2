# The batch layer: the privacy model and its evaluations as library calls (labels, sweep,
# fronts, crowds, planners), the experiment runner above them, and the benchmarks and command
# line on top.
add_subdirectory(stats)       # privmap::stats: bootstrap intervals, paired tests, variance split
add_subdirectory(labels)      # privmap::labels: edge labels, the labeller, label files, costs
add_subdirectory(sweep)       # privmap::sweep: queries, weight sweeps, their tables
add_subdirectory(fronts)      # privmap::fronts: every weight at once, hulls, Pareto fronts
add_subdirectory(sensors)     # privmap::sensors: several cameras and targeted double agents
add_subdirectory(audit)       # privmap::audit: any trajectory's privacy and implied weights
add_subdirectory(crowds)      # privmap::crowds: crowd instances and studies on one roadmap
add_subdirectory(planners)    # privmap::planners: OMPL planners measured, via OMPL's Benchmark
add_subdirectory(view)        # privmap::view: glTF scenes, the viewer page, headless stills
add_subdirectory(experiment)  # privmap::experiment: experiment files, cache, runner, report
add_subdirectory(workflow)    # privmap::workflow: the experiment as Snakemake jobs, shards
add_subdirectory(bench)       # privmap_bench (private): `privmap bench`
add_subdirectory(cli)         # privmap_cli (private) and the privmap executable

# `import privmap` (docs/python.md). Off in the sanitizer build by default: an ASan-built
# extension needs the sanitizer runtime preloaded into an uninstrumented interpreter.
if(PRIVMAP_SANITIZE)
  set(privmap_python_default OFF)
else()
  set(privmap_python_default ON)
endif()
option(PRIVMAP_BUILD_PYTHON "Build the Python module (pybind11, for /usr/bin/python3)"
       ${privmap_python_default})
if(PRIVMAP_BUILD_PYTHON)
  add_subdirectory(python)    # privmap_python: `import privmap`, above everything else
endif()
