scenarios: [
