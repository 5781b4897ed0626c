problems: [sphere]
algorithms: [pso]
