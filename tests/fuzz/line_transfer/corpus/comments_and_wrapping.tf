' comment lines anywhere, lists across lines, commas, repeat counts
rao - line dynamics
Wire rope, two tension levels, two deviations
2, NT (Max. = 4)
' levels
1.2E3
2400.
2 NS
1.5 3.
2 ND ' depths
250., 500.
3 NF (rad/s)
0. .5
1.D0
---- Curves ----
T1 S1 D1
10. 20. 30.
T1 S1 D2
3*12.5
T1 S2 D1
11. 21.
31.
T1 S2 D2
4. 5. 6. / ignored
T2 S1 D1
100 200 300
T2 S1 D2
1E2 2E2 3E2
T2 S2 D1
 +99.5  199.5  299.5
T2 S2 D2
0 0 0
