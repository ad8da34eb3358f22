# unit tests of sim: scorpion_add_unit_test(sim <files>)
