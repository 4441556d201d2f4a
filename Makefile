# The targets live in Makefile.repro: make reproduce | make test | make bench | make build; `make` lists them
include Makefile.repro
