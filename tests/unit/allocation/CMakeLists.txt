# unit tests of allocation: scorpion_add_unit_test(allocation <files>)
