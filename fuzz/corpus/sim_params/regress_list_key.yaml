simulation: {step: 0.001}
? [laser]
: {rate: 10}
