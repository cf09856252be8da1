RAO - LINE DYNAMICS
One curve
1
500.
1
2.
1
300.
1
0.6
**** Curves ****
d = d (i), D = D1, S = S1, T = T1
  42.
