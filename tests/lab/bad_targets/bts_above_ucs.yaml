# expect: UCS: 1e\+06 Pa is not above BTS
name: bad
E: 8.0e9
nu: 0.25
UCS: 1.0e6
BTS: 2.0e6
