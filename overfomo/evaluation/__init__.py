"""The paper's evaluation protocol (section 4) and the demo, as resumable stages with files between them.

For every field, nominal speed and method: plan -> fly in the SITL bridge (lockstep, own ports, a few
flights in parallel) -> stitch -> score; plus the ideal (STC-PA at 2 m/s without blur) per field. Every
stage writes its output under OUT in the places `paths.EvalPaths` names, and a flight whose `score.json`
exists is not flown again, so an interrupted evaluation resumes where it stopped (OpenDroneMap-style).
At the end: results.csv / results.json, the paper's figures and report.md / report.html.

    specs      what to run: methods, field and flight specs, the configuration
    paths      where every file goes under OUT
    processes  `overfomo` child processes: one command, one lockstep SITL flight (sitl + fly), failures
    stages     field -> plan -> law -> fly -> score for one flight, and the result it hands on
    runner     every flight through its stages, a few in parallel; results.csv / results.json
    comparison the summary table, the comparison with STC-PA, the paired differences (bootstrap)
    report_figures  what the figures show, read from the run folder (SSIM histograms, maps, paths)
    report     report.md / report.html with its tables and figures
"""
