# unit tests of proto: scorpion_add_unit_test(proto <files>)
