# Pictures of drum cases (python/drumSection.py: bin/plotDrumSection and
# the drumSection.png of bin/plotDrumObservables)
rgif_test(plots.drumSection2D drumSection2D.sh TIMEOUT 300 LABELS observables quick)
rgif_test(plots.drumSection3D drumSection3D.sh TIMEOUT 300 LABELS observables quick)
