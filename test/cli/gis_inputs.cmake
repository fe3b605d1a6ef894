# GIS habits in the inputs: features chosen by property (--where), Z coordinates
# dropped with a warning, EWKT SRIDs kept. Included from CMakeLists.txt (cli_test, ${data}, ${io}).
