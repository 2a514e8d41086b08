ddashboard: {view: [front, rear]}
