# GUI tests (Qt6 + VTK), run under xvfb-run; see app/studio.
