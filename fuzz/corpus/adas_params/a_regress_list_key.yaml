aadas: {? [max_speed]: 1}
