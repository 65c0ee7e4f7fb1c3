# Platform: the development environment and the parallel decomposition
rgif_test(platform.environment environment.sh LABELS platform quick)
rgif_test(platform.installOptions installOptions.sh TIMEOUT 60 LABELS platform quick)
rgif_test(platform.allrunOptions allrunOptions.sh TIMEOUT 60 LABELS platform quick)
rgif_test(platform.metisDecomposition metisDecomposition.sh
    LABELS platform parallel PROCESSORS 2)
