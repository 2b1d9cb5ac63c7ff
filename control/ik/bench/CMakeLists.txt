# benchmark added below
