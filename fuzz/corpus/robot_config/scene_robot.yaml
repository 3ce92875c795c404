radius: 0.23
driver: sim
url: http://127.0.0.1:8080
max_speed: 0.15
