# bin/foamRun (OpenFOAM v1912 has none): a small 2D drum run by foamRun
# against the same run by hand, serial and on 2 processes; its error
# messages and the rule that it defers to OpenFOAM's own foamRun
rgif_test(foamRun.serial serial.sh TIMEOUT 300 LABELS foamRun quick)
rgif_test(foamRun.parallel parallel.sh TIMEOUT 300
    LABELS foamRun quick parallel PROCESSORS 2)
rgif_test(foamRun.errors errors.sh TIMEOUT 300 LABELS foamRun quick)
