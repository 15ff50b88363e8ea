packages:
  - libs/*
  - apps/*
  - e2e

catalog:
  three: 0.187.0
  "@types/three": ^0.187.0
  react: ^19.2.0
  react-dom: ^19.2.0
  "@types/react": ^19.2.0
  "@types/react-dom": ^19.2.0
  "@react-three/fiber": ^9.8.2
  "@colyseus/core": 0.18.17
  "@colyseus/schema": 5.0.34
  "@colyseus/sdk": 0.18.4
  "@colyseus/ws-transport": 0.18.4
  "@colyseus/testing": 0.18.6
  "@colyseus/redis-presence": 0.18.5
  "@colyseus/redis-driver": 0.18.3
  zustand: ^5.1.0

onlyBuiltDependencies:
  - esbuild
