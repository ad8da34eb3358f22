# unit tests of control: scorpion_add_unit_test(control <files>)
