# The targets live in Makefile.repro: make reproduce | make test | make bench | make build
include Makefile.repro
