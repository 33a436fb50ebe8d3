# expect: nu: 0.5 is out of range: must be > -1 and < 0.5
name: bad
E: 8.0e9
nu: 0.5
UCS: 9.9e6
BTS: 1.47e6
