# placeholder until the behaviour units land
