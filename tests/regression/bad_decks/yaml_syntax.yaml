# expect: yaml_syntax.yaml:[0-9]+:[0-9]+: YAML syntax error
name: bad
domain: {lo: [0, 0, 0], hi: [0.03, 0.03, 0.03]
time: {steps: 10}
